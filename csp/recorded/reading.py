"""csp's own reading of a raw response: PDDL-style lines directly, natural-language lines through a set's names.

PlanBench's prompts speak of actions and objects in words its config states (`actions`: "unstack the
{} from on top of the {}"; `encoded_objects`: a -> "red block", or a letter -> "package_{}" for
p0, "location_{}_{}" for l0-1). A line of the answer is an action when, in canonical form, it is
exactly one of those sentences with the objects' words in its slots. The canonical form: the part
between the last `[PLAN]` and `[PLAN END]` when the response has those markers, NFKC, lower case,
markdown marks (`*`, backticks) dropped, a list marker (`-`, `1.`, `Step 1:`) and a trailing `.`,
`,` or `;` ignored, runs of whitespace as one. A line holding parentheses is read as PDDL
(csp.tasks.pddl.answer). Otherwise a line that starts with an action's verb (the sentence's words
before its first object: "unstack", "pick up", "load") is that action applied to the objects it names,
in the order it names them; the words between them are not read ("unstack the red block from the
blue block" is the unstack of "from on top of"). Such a line naming another number of objects than
the action takes is `malformed`: csp does not guess which were meant (PlanBench's own translation
drops or repairs such lines, one cause of the format differences the agreement tables list). Other
lines are prose. An object may also be named without the word all objects share ("red" for "red
block", "a" for "object a"); an aside in parentheses and an explanation after a colon or a dash are
not part of the action; a numbered list that starts again at 1 states the plan again (a summary),
and the last statement counts.

When two actions share their words (Logistics: load-truck and load-airplane are both "load {} into {}
at {}"), the objects decide: the action whose static unary preconditions (TRUCK ?t) hold of them.
"""

from __future__ import annotations

import re

from pydantic import BaseModel

from csp.tasks.base import ParseError
from csp.tasks.parsing import canonical_text
from csp.tasks.pddl.answer import PddlPlan, read_action
from csp.tasks.pddl.grounding import holds
from csp.tasks.pddl.models import Domain, GroundAction, Problem

_MARKER = re.compile(r"^(?:[-•]\s*|\d+\s*[:.)]\s*|step\s*\d+\s*[:.)-]?\s*)")
_PLAN_START = re.compile(r"\[(?:query )?plan\]", re.I)
_PLAN_END = re.compile(r"\[(?:query )?plan[ _]end\]", re.I)
_ARTICLES = {"the", "a", "an"}
_ASIDE = re.compile(r"\([^()]*\)")  # "(this frees the blue block)": an aside, not part of the action
_EXPLANATION = re.compile(r":\s|\s[-–—]\s")  # "unstack ...: since the hand is empty ..." explains the action
_NUMBER = re.compile(r"^\s*(?:[-•*]\s*)*\**\s*(?:step\s*)?(\d+)\s*[:.)]", re.I)


class Template(BaseModel):
    """One action's sentence: its verb (the words before the first object) and how many objects it names."""

    action: str
    verb: str
    arity: int


class Vocabulary(BaseModel):
    """A problem's words: each action's sentence, each object's words."""

    templates: list[Template]
    objects: dict[str, str]  # words -> PDDL object


def object_words(problem: Problem, encoded: dict[str, str]) -> dict[str, str]:
    """The words of each object the config names (whole names first, then `letter` + numbers)."""
    words: dict[str, str] = {}
    for name in problem.objects:
        if name in encoded:
            words[" ".join(encoded[name].lower().split())] = name
            continue
        found = re.fullmatch(r"([a-z]+)(\d+(?:-\d+)*)", name)
        if found and found.group(1) in encoded:
            numbers = found.group(2).split("-")
            template = encoded[found.group(1)]
            if template.count("{}") == len(numbers):
                words[template.format(*numbers).lower()] = name
    return words


def vocabulary(problem: Problem, actions: dict[str, str], encoded: dict[str, str]) -> Vocabulary:
    """The sentences and object words of a problem under a set's config."""
    templates = []
    for action, sentence in actions.items():
        text = " ".join(sentence.lower().split())
        words = text.split("{}")[0].split()
        while words and words[-1] in _ARTICLES:
            words.pop()
        templates.append(Template(action=action.lower(), verb=" ".join(words) or action.lower(),
                                  arity=text.count("{}")))
    names = object_words(problem, encoded)
    return Vocabulary(templates=templates, objects={**short_names(names), **names})


def short_names(words: dict[str, str]) -> dict[str, str]:
    """The objects' names without the word every one of them has ("red" for "red block", "a" for "object a"),
    where that leaves each a name of its own."""
    split = {w: w.split() for w in words}
    shared = set.intersection(*(set(p) for p in split.values())) if split else set()
    short = {" ".join(x for x in parts if x not in shared): words[w] for w, parts in split.items()}
    if not shared or "" in short or len(short) != len(words):
        return {}
    return short


def _named_objects(text: str, objects: dict[str, str]) -> list[str]:
    """The objects a line names, in order (longest words first where names overlap)."""
    alternatives = "|".join(re.escape(w) for w in sorted(objects, key=len, reverse=True))
    if not alternatives:
        return []
    return [objects[m.group(1)] for m in re.finditer(rf"(?<![\w-])({alternatives})(?![\w-])", text)]


def plan_span(response: str) -> str:
    """The part of a response between its last `[PLAN]` and the `[PLAN END]` after it (all of it without markers)."""
    starts = list(_PLAN_START.finditer(response))
    body = response[starts[-1].end():] if starts else response
    end = _PLAN_END.search(body)
    return body[: end.start()] if end else body


def canonical_line(line: str) -> str:
    """A line in the canonical form the module docstring states."""
    text = " ".join(re.sub(r"[*`]", "", canonical_text(line)).lower().split())
    text = _MARKER.sub("", text)
    return text.rstrip(".,;: ").strip()


def _static_unary(domain: Domain) -> set[str]:
    changed = {lit.predicate for s in domain.schemas for lit in (*s.add, *s.delete)}
    return {p.name for p in domain.predicates if len(p.parameters) == 1 and p.name not in changed}


def _fits(domain: Domain, problem: Problem, action: GroundAction) -> bool:
    """Whether the objects meet the action's static unary preconditions (what makes a truck a truck)."""
    schema = domain.schema_named(action.name)
    if schema is None or len(schema.parameters) != len(action.args):
        return False
    binding = {p.name: a for p, a in zip(schema.parameters, action.args, strict=True)}
    static = _static_unary(domain)
    state = frozenset(problem.init)
    return all(holds(lit, binding, state) for lit in schema.preconditions if lit.predicate in static)


def read_line(line: str, vocab: Vocabulary, domain: Domain, problem: Problem) -> GroundAction | ParseError | None:
    """One line as an action, a ParseError (an action's verb, but no sentence of the set), or None (prose)."""
    text = canonical_line(line)
    if not text:
        return None
    if text.startswith("("):
        action = read_action(text)
        return action if action is not None else ParseError(message=f"not one PDDL action: {line.strip()[:80]!r}")
    text = _ASIDE.sub(" ", text)
    text = _EXPLANATION.split(text, maxsplit=1)[0].strip()
    verbs = [t for t in vocab.templates if re.match(rf"{re.escape(t.verb)}(?![\w-])", text)]
    if not verbs:
        return None
    longest = max(len(t.verb) for t in verbs)  # "unstack" is not read as "stack"; "pick up" before "pick"
    verbs = [t for t in verbs if len(t.verb) == longest]
    named = _named_objects(text, vocab.objects)
    matches = [GroundAction(name=t.action, args=tuple(named)) for t in verbs if t.arity == len(named)]
    if len(matches) > 1:
        matches = [m for m in matches if _fits(domain, problem, m)] or matches
    if len(matches) == 1:
        return matches[0]
    if len(matches) > 1:
        return ParseError(message=f"the words fit several actions ({', '.join(m.name for m in matches)}): {text!r}")
    takes = " or ".join(sorted({str(t.arity) for t in verbs}))
    return ParseError(message=f"names {len(named)} objects where {verbs[0].verb!r} takes {takes}: {text[:80]!r}")


def read_response(response: str, vocab: Vocabulary, domain: Domain, problem: Problem) -> PddlPlan | ParseError:
    """The plan of a raw response under csp's reading (module docstring); never raises."""
    steps: list[GroundAction] = []
    for line in plan_span(response).splitlines():
        read = read_line(line, vocab, domain, problem)
        if isinstance(read, ParseError):
            return read
        if read is not None:
            number = _NUMBER.match(canonical_text(line))
            if number is not None and int(number.group(1)) == 1:
                steps = []  # a list numbered from 1 again states the plan again (a summary): the last one counts
            steps.append(read)
    if not steps:
        return ParseError(message="no actions found in the response")
    return PddlPlan(steps=steps)
