"""The PDDL text unified-planning's reader is given: checked and rewritten where its grammar is narrower than PDDL.

unified-planning's PDDL reader (i) reports an unclosed parenthesis where the file ends, not where it
is; (ii) refuses requirements it has no grammar for (derived predicates, probabilistic effects) as
syntax errors; (iii) expects `:init` before `:goal`, although PDDL allows either order (PDDLGym
writes the goal first); (iv) reads an object named like a predicate (valid PDDL: they are separate
namespaces) as that predicate. Here (i) and (ii) become one-line errors naming the line or the
requirement, and (iii) and (iv) are rewritten with every other line left at its own number, so the
reader's own errors still point at the user's lines. Objects renamed for (iv) carry `OBJECT_SUFFIX`,
which `csp_name` takes off again.
"""

from __future__ import annotations

import re

from pydantic import BaseModel

OBJECT_SUFFIX = "--object"  # a valid name ending that user files do not use in practice
_COMMENT = re.compile(r";[^\n]*")
_TOKEN = re.compile(r"\(|\)|[^\s()]+")
# requirements unified-planning's grammar cannot read, and the construct that needs each
_UNREADABLE = {":derived-predicates": "(:derived", ":probabilistic-effects": "(probabilistic",
               ":non-deterministic": "(oneof"}
_SECTIONS = {":action", ":predicates", ":types", ":constants", ":functions", ":derived", ":durative-action",
             ":objects", ":init", ":goal", ":metric", ":requirements", ":constraints"}


class TextProblem(BaseModel):
    """A problem with the text: its line and what is wrong."""

    line: int | None
    message: str


class Paren(BaseModel):
    """An opening parenthesis: where it is and the keyword after it."""

    line: int
    offset: int
    head: str


def _tokens(text: str) -> list[tuple[str, int, int]]:
    """Tokens with their line and offset, comments blanked (same length, so offsets hold)."""
    clean = _COMMENT.sub(lambda m: " " * len(m.group()), text)
    out = []
    for match in _TOKEN.finditer(clean):
        out.append((match.group(), clean.count("\n", 0, match.start()) + 1, match.start()))
    return out


def _line_opens(text: str, lineno: int) -> int:
    clean = _COMMENT.sub("", text.splitlines()[lineno - 1])
    return clean.count("(") - clean.count(")")


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def _unclosed_line(text: str, first: int, last: int) -> int:
    """The line between `first` and `last` that most likely lost its `)`: the last one opening more than it
    closes whose next line is not indented deeper (a line that opens a block indents what follows), else the
    section's last line (where its own `)` belongs)."""
    lines = text.splitlines()
    last = min(last, len(lines))
    suspect = next((k for k in range(last, first - 1, -1) if lines[k - 1].strip()), first)
    for k in range(first, last + 1):
        if _line_opens(text, k) <= 0:
            continue
        following = next((lines[j] for j in range(k, len(lines)) if lines[j].strip()), None)
        if following is None or _indent(following) <= _indent(lines[k - 1]):
            suspect = k
    return suspect


def balance_problem(text: str) -> TextProblem | None:
    """An unmatched parenthesis, at its own line; None when every parenthesis is matched."""
    stack: list[Paren] = []
    tokens = _tokens(text)
    for k, (tok, line, offset) in enumerate(tokens):
        if tok == "(":
            head = tokens[k + 1][0].lower() if k + 1 < len(tokens) else ""
            if head in _SECTIONS and len(stack) > 1:
                inner = stack[1]  # the section still open: one of its lines lost its ')'
                return TextProblem(line=_unclosed_line(text, inner.line, line - 1),
                                   message=f"'(' is never closed (the {inner.head} section of line {inner.line} "
                                           f"runs into the {head} of line {line})")
            stack.append(Paren(line=line, offset=offset, head=head))
        elif tok == ")":
            if not stack:
                return TextProblem(line=line, message="')' closes nothing")
            stack.pop()
            if not stack and k + 1 < len(tokens):  # the outermost form ends, yet text follows: one ')' too many
                return TextProblem(line=line, message=f"')' closes the outermost form, yet line {tokens[k + 1][1]} "
                                                      f"continues it (one ')' too many)")
    if stack:
        inner = stack[-1] if len(stack) == 1 else stack[1]
        return TextProblem(line=_unclosed_line(text, inner.line, text.count("\n") + 1),
                           message="'(' is never closed before the end of the file")
    return None


def requirement_problem(text: str) -> TextProblem | None:
    """A requirement the reader has no grammar for, declared or used, named; None otherwise."""
    lower = _COMMENT.sub("", text).lower()
    for requirement, construct in _UNREADABLE.items():
        at = lower.find(requirement)
        if at < 0:
            at = lower.find(construct)
        if at >= 0:
            return TextProblem(line=lower.count("\n", 0, at) + 1, message=f"needs {requirement}")
    return None


def _top_sections(tokens: list[tuple[str, int, int]]) -> list[tuple[str, int, int]]:
    """The sections directly inside `(define ...)`: keyword, start and end offset (end exclusive)."""
    sections, depth, start, head = [], 0, 0, ""
    for k, (tok, _line, offset) in enumerate(tokens):
        if tok == "(":
            depth += 1
            if depth == 2:
                start, head = offset, tokens[k + 1][0].lower() if k + 1 < len(tokens) else ""
        elif tok == ")":
            if depth == 2:
                sections.append((head, start, offset + 1))
            depth -= 1
    return sections


def goal_after_init(text: str) -> str:
    """The problem with its `:goal` section moved after `:init` when it came first; every other line keeps its
    number (the goal's own lines are left blank and the goal joined onto the line where `:init` ends)."""
    sections = {head: (start, end) for head, start, end in _top_sections(_tokens(text))}
    if ":goal" not in sections or ":init" not in sections or sections[":goal"][0] > sections[":init"][0]:
        return text
    (g0, g1), (_i0, i1) = sections[":goal"], sections[":init"]
    goal = _COMMENT.sub("", text[g0:g1])
    blanked = text[:g0] + re.sub(r"[^\n]", " ", text[g0:g1]) + text[g1:i1]
    return blanked + " " + " ".join(goal.split()) + text[i1:]


def _section_tokens(tokens: list[tuple[str, int, int]], head: str) -> list[tuple[str, int, int]]:
    """The tokens inside the first `(head ...)` section, without its keyword and its own parentheses."""
    for k in range(len(tokens) - 1):
        if tokens[k][0] == "(" and tokens[k + 1][0].lower() == head:
            depth, inner = 1, list[tuple[str, int, int]]()
            for tok in tokens[k + 2:]:
                depth += (tok[0] == "(") - (tok[0] == ")")
                if depth == 0:
                    return inner
                inner.append(tok)
    return []


def predicate_names(domain_text: str) -> set[str]:
    """The names of the domain's predicates (the first word of each entry of `:predicates`)."""
    inner = _section_tokens(_tokens(domain_text), ":predicates")
    return {inner[k + 1][0].lower() for k in range(len(inner) - 1) if inner[k][0] == "("}


def _object_names(problem_tokens: list[tuple[str, int, int]]) -> set[str]:
    words = [t.lower() for t, _l, _o in _section_tokens(problem_tokens, ":objects")]
    return {w for k, w in enumerate(words) if w != "-" and (k == 0 or words[k - 1] != "-")}


def rename_clashing_objects(domain_text: str, problem_text: str) -> str:
    """The problem with each object named like a predicate renamed (`OBJECT_SUFFIX` added) wherever it stands
    as an object: in `:objects` and as an argument, never as the predicate of an atom."""
    tokens = _tokens(problem_text)
    clashing = predicate_names(domain_text) & _object_names(tokens)
    if not clashing:
        return problem_text
    out, last = [], 0
    for k, (tok, _line, offset) in enumerate(tokens):
        if tok.lower() in clashing and k > 0 and tokens[k - 1][0] != "(":
            out += [problem_text[last:offset + len(tok)], OBJECT_SUFFIX]
            last = offset + len(tok)
    return "".join(out) + problem_text[last:]


def csp_name(up_name: str) -> str:
    """The user's name of an object unified-planning knows under a rewritten name."""
    name = up_name.lower()
    return name.removesuffix(OBJECT_SUFFIX)
