"""Blocksworld: restack lettered blocks on a fixed set of stacks into alphabetical goal towers.

Answer: one line per move, `Move X from S to D` (S, D stack numbers; the prefix `stack` is
optional).

Canonical reading (strict), before any rule: markdown emphasis and code marks (`*`, `_`, a
backtick) are dropped and list markers (`-`, `1.`, `Step 1:`) ignored; keywords are read in any
case; a block is read NFKC-normalised and, if then ASCII, upper-cased (`b`, `Ｂ` and `B` are block B;
the dotless `ı` is no `I`); a stack
is read NFKC-normalised, with or without the prefix `stack` (any case, a space allowed) and with
zero padding (`stack 01`, `Stack1`, `１` are stack 1); a trailing `.`, `,` or `;` ends a move.
Lines that are not moves are prose and skipped, including a header that ends with `:` and names
no stack numbers ("Move sequence from start to goal:"). Every rule compares these canonical
block letters and stack numbers. Verdict codes, checked in this order per move:

- `malformed`: no move lines, a line that starts with "move" but is not a move, or a move naming a
  second source or destination ("Move B from 3 to 1 to 2").
- `unknown_block`: X is not a block of the instance.
- `unknown_stack`: S or D is not a stack number of the instance (e.g. `table`).
- `same_stack`: S equals D.
- `wrong_source`: X is not on stack S.
- `not_top_block`: X is on stack S but under another block.
- `goal_not_reached`: after the last move a stack differs from the goal (empty stacks ignored).

Scorings: `paper` is the released checker (csp.tasks.blocksworld.paper), format included:
every line of the last `<<<...>>>` span must be exactly `Move X from S to D`, blocks as written;
it lets the top block "move" from a stack onto the same stack, a no-op that counts as a move.
`strict` reads the spellings above and fails that no-op as `same_stack`.
"""

from __future__ import annotations

import random
import re
from typing import Any

from csp.tasks.base import (
    Action,
    FamilyOffers,
    IllegalAction,
    MysteryTask,
    PaperReading,
    ParseError,
    PublishedFigures,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.blocksworld import paper, search
from csp.tasks.blocksworld.models import (
    BlockMove,
    BlocksworldInstance,
    BlocksworldLimits,
    BlocksworldPlan,
    BlocksworldTier,
    Stacks,
)
from csp.tasks.blocksworld.rules import (
    apply_move,
    canonical_block,
    canonical_stack,
    move_text,
    stack_index,
    validate_strict,
)
from csp.tasks.offers import Bench, Drawing, MutationHook, PddlEncoding, PublishedReader
from csp.tasks.parsing import canonical_text, extract_answer

_MOVE = re.compile(
    r"\bmove\s+(?:block\s+)?(?P<block>[^\s,;]+)\s+from\s+(?:stack\s*)?(?P<src>[^\s,;]+)\s+"
    # `move` is a word ("Remove I from 1 to 2" is no move); a `.` or `:` ends the destination
    # only before a space or the line end (`2.5` is no stack 2).
    r"to\s+(?:stack\s*)?(?P<dst>[^\s,;]+?)(?=[\s,;]|[.:](?!\S)|$)",
    re.IGNORECASE,
)
_LINE_START = re.compile(r"^\W*(?:step\s*\d+\s*[:.)-]?\s*|\d+\s*[:.)-]\s*)?move\b", re.IGNORECASE)
_FROM = re.compile(r"\bfrom\b", re.IGNORECASE)
# `move`, a one-character token and a number later: a move of a block (blocks are letters), however
# broken ("Move C to 3"); "Move a few blocks around:" names no stack number and stays prose.
_MOVE_OF_BLOCK = re.compile(r"^\W*(?:step\s*\d+\s*[:.)-]?\s*|\d+\s*[:.)-]\s*)?move\s+(?:block\s+)?\S\s.*\d",
                            re.IGNORECASE)
_DECORATION = re.compile(r"[*_`]")
# After a move, another `to`/`from` with a stack number: the move's endpoints are ambiguous.
_SECOND_ENDPOINT = re.compile(r"\b(?:to|from)\s+(?:stack\s*)?[^\s,;]*\d", re.IGNORECASE)
_STACK_NUMBER = re.compile(r"^(?:stack\s*)?[0-9]+$", re.IGNORECASE)
_DEFAULT_OFFLINE_S = 600.0


def _show(stacks: Stacks | list[list[str]]) -> str:
    """Stacks as prompt lines `stack1: A B`."""
    return "\n".join(f"stack{k + 1}: {' '.join(s) if s else '(empty)'}" for k, s in enumerate(stacks))


def _to_ints(stacks: Stacks | list[list[str]]) -> tuple[tuple[int, ...], ...]:
    """Letters to the small ints the search works on (A is 0)."""
    return tuple(tuple(ord(b) - ord("A") for b in s) for s in stacks)


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.blocksworld import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.blocksworld import mutations

    return mutations.canonical_mutations


def _published() -> PublishedReader:
    from csp.tasks.blocksworld import published

    return published


def _bench() -> Bench:
    from csp.tasks.blocksworld import bench

    return bench


def _pddl_encoding() -> PddlEncoding:
    from csp.tasks.blocksworld import pddl

    return pddl.ENCODING


@register
class Blocksworld(Task[BlocksworldInstance, BlocksworldPlan], ReplayableTask[BlocksworldInstance, BlocksworldPlan],
                  MysteryTask[BlocksworldInstance]):
    """The Blocksworld family: generator, prompt, parser, validator and optimal reference solver."""

    name = "blocksworld"
    title = "Blocksworld"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, published=_published, bench=_bench, pddl_encoding=_pddl_encoding,
        # The texts the released evaluation hands its checker (csp/tasks/blocksworld/README.md, `paper`).
        paper_reading=PaperReading(script="run_Blocksworld_RoboSteer_test.py", judges_response=True, token_limit=2000, on_timeout="empty"),
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=2, success_pct={
            "csp": 48.2, "only_question": 0.7, "code_answer": 0.4, "code_interpreter": 0.0,
            "saycan": 0.7, "hmas2": 1.4, "csp_no_complexity": 41.4, "csp_no_checker": 39.3}))
    instance_model = BlocksworldInstance
    plan_model = BlocksworldPlan
    tier_model = BlocksworldTier
    limits_model = BlocksworldLimits
    step_limit = 40

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> BlocksworldInstance:
        """Blocks in random order on uniform initial stacks; alphabetical towers on uniform goal stacks."""
        params = spec.tier_params(tier, BlocksworldTier)
        n_blocks, n_stacks = params.blocks, params.stacks
        n_goal = spec.limits_as(BlocksworldLimits).goal_stacks
        if not (1 <= n_blocks <= 26 and n_goal >= 1 and n_stacks >= max(n_goal, 3)):
            raise ValueError(f"blocksworld tier {tier}: need 1..26 blocks and at least max(3, goal stacks) stacks")
        rng = random.Random(seed)
        letters = [chr(ord("A") + i) for i in range(n_blocks)]
        order = letters[:]
        rng.shuffle(order)
        initial: list[list[str]] = [[] for _ in range(n_stacks)]
        for b in order:
            initial[rng.randrange(n_stacks)].append(b)
        goal: list[list[str]] = [[] for _ in range(n_goal)]
        for b in letters:
            goal[rng.randrange(n_goal)].append(b)
        inst = BlocksworldInstance(task=self.name, id=instance_id, tier=tier, seed=seed, initial=initial, goal=goal)
        if tuple(map(tuple, initial)) == inst.goal_stacks():
            raise RejectedInstance("initial state already is the goal")
        return inst

    def symmetry_key(self, instance: BlocksworldInstance) -> str:
        """Stacks with each block named by its place in the goal (stack, height): letters are only names,
        so two instances that differ by a renaming of blocks have the same key."""
        where: dict[str, tuple[int | str, int]] = {
            b: (i, h) for i, stack in enumerate(instance.goal) for h, b in enumerate(stack)}
        rest = [b for stack in instance.initial for b in stack if b not in where]
        where |= {b: ("free", k) for k, b in enumerate(rest)}
        return repr(([len(s) for s in instance.goal], [[where[b] for b in s] for s in instance.initial]))

    def mystery_vocabulary(self, instance: BlocksworldInstance) -> list[str]:
        """Words the mystery variant renames. Block names stay letters (as in PlanBench's Mystery Blocksworld); kinds, actions and predicates are renamed."""
        return ["Blocksworld", "block", "stack", "move", "top", "bottom", "table", "put", "take", "takes"]

    def prompt(self, instance: BlocksworldInstance) -> str:
        n = instance.n_stacks
        empty_rule = ""
        if n > len(instance.goal):
            extra = ", ".join(f"stack{k + 1}" for k in range(len(instance.goal), n))
            empty_rule = f" {extra} must be empty at the end."
        return (
            f"Blocksworld task. There are {n} stacks, each listed from bottom to top.\n\n"
            f"Initial state:\n{_show(instance.initial)}\n\n"
            f"Goal state:\n{_show(instance.goal_stacks())}\n\n"
            "Rules: a move takes the top block of one stack and puts it on top of another stack. "
            "Only the top block of a stack can move. There is no table and no new stack can be made: "
            f"blocks are always on stacks 1 to {n}.{empty_rule} Reach the goal state with as few moves "
            "as possible.\n\n"
            "Answer format: one move per line, `Move X from S to D`, where X is a block and S and D are "
            "stack numbers. For example, in a different world with stack1: A B, stack2: (empty), "
            "stack3: C, this answer is legal and ends with stack1: A C, stack2: B, stack3: (empty):\n"
            "<<<\nMove B from 1 to 2\nMove C from 3 to 1\n>>>\n\n"
            "Wrap your final answer in <<< and >>>."
        )

    def parse(self, text: str) -> BlocksworldPlan | ParseError:
        try:
            return _read_moves(extract_answer(text))
        except Exception as exc:  # a parser must turn any input into a verdict
            return ParseError(message=f"unreadable answer: {type(exc).__name__}: {str(exc)[:80]}")

    def validate(self, instance: BlocksworldInstance, plan: BlocksworldPlan,
                 scoring: Scoring = Scoring.STRICT) -> Verdict:
        if Scoring(scoring) is Scoring.PAPER:
            return paper.check(instance, f"<<<{self.format_answer(instance, plan)}>>>")
        return validate_strict(instance, plan)

    def check_paper(self, instance: BlocksworldInstance, text: str) -> Verdict:
        """The released checker on the raw response (csp.tasks.blocksworld.paper)."""
        return paper.check(instance, text)

    def solve(self, instance: BlocksworldInstance, budget_s: float | None = None) -> Reference:
        budget = _DEFAULT_OFFLINE_S if budget_s is None else budget_s
        result = search.solve(_to_ints(instance.initial), _to_ints(instance.goal_stacks()), time_limit=budget)
        assert result.moves is not None and result.cost is not None
        answer = "\n".join(move_text(chr(ord("A") + b), s + 1, d + 1) for b, s, d in result.moves)
        method = ("A* with an admissible bound (misplaced blocks, forced second moves, precedence "
                  "deadlock cycles): no open node below the plan length" if result.proven else
                  "admissible bound: least f-value left open by A* (misplaced blocks, forced second "
                  "moves, precedence deadlock cycles)")
        return Reference(answer=answer, cost=float(result.cost), lower_bound=float(result.lower_bound),
                         bound_method=method, proven=result.proven, solver="blocksworld_search.astar",
                         seconds=round(result.seconds, 3))

    def format_answer(self, instance: BlocksworldInstance, plan: BlocksworldPlan) -> str:
        lines = []
        for m in plan.moves:
            src = stack_index(m.source, instance.n_stacks)
            dst = stack_index(m.dest, instance.n_stacks)
            lines.append(move_text(m.block, src + 1 if src is not None else m.source,
                                    dst + 1 if dst is not None else m.dest))
        return "\n".join(lines)

    # -- incremental interface -------------------------------------------------------------
    def initial_state(self, instance: BlocksworldInstance) -> Stacks:
        return tuple(tuple(s) for s in instance.initial)

    def legal_actions(self, instance: BlocksworldInstance, state: Stacks) -> list[Action]:
        actions = []
        for s, stack in enumerate(state):
            if not stack:
                continue
            for d in range(len(state)):
                if d != s:
                    actions.append(Action(text=move_text(stack[-1], s + 1, d + 1), data=(stack[-1], s + 1, d + 1)))
        return actions

    def apply_step(self, instance: BlocksworldInstance, state: Stacks, actions: list[Action]) -> Stacks:
        if len(actions) != 1:
            raise IllegalAction("malformed", f"one move per step, got {len(actions)}")
        move = _action_move(actions[0])
        if move is None:
            raise IllegalAction("malformed", f"not a move of the form 'Move X from S to D': {actions[0].text!r}")
        return apply_move(state, move, set(instance.blocks()))

    def is_goal(self, instance: BlocksworldInstance, state: Stacks) -> bool:
        return tuple(state) == instance.goal_stacks()

    def distance_to_goal(self, instance: BlocksworldInstance, state: Stacks) -> float:
        return float(search.lower_bound(_to_ints(state), _to_ints(instance.goal_stacks())))

    def assemble(self, instance: BlocksworldInstance, steps: list[list[Action]]) -> str:
        return "\n".join(a.text for step in steps for a in step)

    def describe_state(self, instance: BlocksworldInstance, state: Stacks) -> str:
        return _show(state)

    def plan_steps(self, instance: BlocksworldInstance, plan: BlocksworldPlan) -> list[list[Action]]:
        """One move per step, stack tokens written as the 1-based numbers `legal_actions` uses."""
        n = len(instance.initial)
        steps = []
        for m in plan.moves:
            src, dst = stack_index(m.source, n), stack_index(m.dest, n)
            src_t = src + 1 if src is not None else m.source
            dst_t = dst + 1 if dst is not None else m.dest
            steps.append([Action(text=move_text(m.block, src_t, dst_t), data=(m.block, src_t, dst_t))])
        return steps


def _read_moves(body: str) -> BlocksworldPlan | ParseError:
    """The moves of an answer body, tokens in canonical form (see the module docstring)."""
    moves: list[BlockMove] = []
    for raw in body.splitlines():
        line = _DECORATION.sub("", canonical_text(raw))
        found = list(_MOVE.finditer(line))
        if line.rstrip().endswith(":") and found and all(
                len(canonical_block(m["block"])) > 1 and not (_STACK_NUMBER.match(m["src"].strip())
                                                              and _STACK_NUMBER.match(m["dst"].strip())) for m in found):
            # A header introducing the moves, e.g. "Move sequence from start to goal:". A block is one
            # letter, so "Move B from one to two:" is a broken move, not a header: a colon must not
            # turn an unknown_stack into a skipped line.
            continue
        if not found and not (_LINE_START.search(line) and _FROM.search(line)) and not _MOVE_OF_BLOCK.search(line):
            continue  # prose such as "Move the blocks as follows:"
        if not found:
            return ParseError(message=f"not a move of the form 'Move X from S to D': {raw.strip()[:80]!r}")
        ends = [m.end() for m in found]
        starts = [m.start() for m in found[1:]] + [len(line)]
        if any(_SECOND_ENDPOINT.search(line[a:b]) for a, b in zip(ends, starts, strict=True)):
            # "Move B from 3 to 1 to 2": readers differ on which stack is meant, so none is chosen.
            return ParseError(message=f"a move names a second source or destination: {raw.strip()[:80]!r}")
        moves += [BlockMove(block=canonical_block(m["block"]), source=canonical_stack(m["src"]),
                            dest=canonical_stack(m["dst"])) for m in found]
    if not moves:
        return ParseError(message="no moves found; expected lines 'Move X from S to D'")
    return BlocksworldPlan(moves=moves)


def _action_move(action: Action) -> BlockMove | None:
    """The move an incremental action stands for (structured data first, else its text)."""
    data: Any = action.data
    if isinstance(data, tuple | list) and len(data) == 3:
        return BlockMove(block=str(data[0]), source=str(data[1]), dest=str(data[2]))
    found = _MOVE.search(action.text)
    if found is None:
        return None
    return BlockMove(block=found["block"].upper(), source=found["src"], dest=found["dst"])
