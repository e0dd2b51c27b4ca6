"""BoxNet, state-sequence form: boxes slide between adjacent cells `C{r},{c}` of a grid, one arm per cell.

Boxes `box1..boxN` start in distinct cells and have distinct goal cells. Answer: a JSON list of
states, each an object box -> cell; the first is the initial state, the last the goal state;
between two states each box stays or moves to a 4-adjacent cell, and at most one box leaves any
cell per step (its one arm). Cells may hold several boxes. Cost: the number of states.

Boxes at their goal stay on the board: the published checker (run_Boxnet_v2_RoboSteer_test.py)
compares the last state with the goal cells and every state must list every box, so a box never
vanishes. Its prompt allows marking a box `"goal"`, but a box so marked must stay marked and the
last state must equal the goal cells, so no accepted plan contains the mark; here it is an
unknown cell. Nor does it freeze a box at its goal: a box may leave its goal and come back.

Validator codes, state by state (`step` is the 0-based index of the offending state):
- `empty_plan`: the list is empty.
- `duplicate_box`: a state names a box twice (strict only).
- `wrong_boxes`: a state misses a box or names one the instance does not have.
- `unknown_cell`: a state puts a box on something that is not a cell of the grid.
- `not_initial`: the first state differs from the initial state.
- `not_adjacent`: a box jumps to a cell that is not 4-adjacent to its previous cell.
- `cell_conflict`: two boxes leave the same cell between two states.
- `not_goal`: the last state differs from the goal state.
Parse failures (no JSON list, a state that is not an object, keys or cells not strings) are
`malformed`.

Canonical reading (strict), before any rule: the answer is the first list of objects in the
answer span (JSON or a Python literal, repeated keys kept so that they can be refused). A box
name is read NFKC-normalised, in any case, spaces dropped and its number unpadded (`Box 01` is
`box1`); a cell as in Gridworld (`C2, 3`, `c02,3`, full-width digits are `C2,3`). Every rule
compares these canonical box names and integer cells, so two spellings of one box in a state
are `duplicate_box`.

Scorings: `paper` is the released checker (csp.tasks.boxnet_v2.paper), format included: the
last span's content through `json.loads` (Python quotes and fences fail; a repeated key keeps
its last value), box names and cells exactly as written, the same transition rules.

Reference solver: csp.tasks.boxnet_v2.cpsat (distance bound, greedy, time-expanded CP-SAT).
"""

from __future__ import annotations

import json
import random
import re
import time

from pydantic import BaseModel, ConfigDict, Field, model_validator

from csp.tasks.base import (
    Action,
    FamilyOffers,
    IllegalAction,
    Instance,
    MysteryTask,
    PaperReading,
    ParseError,
    Plan,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.boxnet.answer import read_steps
from csp.tasks.boxnet_v2 import paper
from csp.tasks.boxnet_v2.cpsat import SlideProblem, manhattan, solve_slide
from csp.tasks.gridworld.task import parse_cell as read_cell
from csp.tasks.offers import Drawing, MutationHook, PublishedReader
from csp.tasks.parsing import canonical_text

_BOX = re.compile(r"^([a-z]+?)0*([0-9]+)$")
Cell = tuple[int, int]


def cell_name(cell: Cell) -> str:
    return f"C{cell[0] + 1},{cell[1] + 1}"


def parse_cell(name: str, rows: int, cols: int) -> Cell | None:
    """The 0-based (row, col) of a cell name in any spelling Gridworld reads, if on the grid; else None."""
    rc = read_cell(name)
    if rc is None:
        return None
    r, c = rc[0] - 1, rc[1] - 1
    return (r, c) if 0 <= r < rows and 0 <= c < cols else None


def canonical_box(name: str) -> str:
    """A box name as the rules compare it: NFKC, lower case, no spaces, number unpadded (`Box 01` -> `box1`)."""
    text = "".join(canonical_text(name).lower().split())
    match = _BOX.match(text)
    return f"{match[1]}{match[2].lstrip('0') or '0'}" if match else text  # unpadded as text: no int() limit


class BoxnetV2Instance(Instance):
    """A rows x cols grid of cells C{r},{c} (1-based) and each box's initial and goal cell."""

    rows: int = Field(gt=0)
    cols: int = Field(gt=0)
    initial: dict[str, str]
    goal: dict[str, str]

    @model_validator(mode="after")
    def _check(self) -> BoxnetV2Instance:
        if list(self.initial) != list(self.goal):
            raise ValueError("initial and goal must name the same boxes in the same order")
        for where in (self.initial, self.goal):
            if any(parse_cell(c, self.rows, self.cols) is None for c in where.values()):
                raise ValueError(f"a cell is not on the {self.rows}x{self.cols} grid")
            if len(set(where.values())) != len(where):
                raise ValueError("start cells and goal cells must each be distinct")
        return self

    def cells(self, where: dict[str, str]) -> tuple[Cell, ...]:
        """The cells of `where` (the initial or goal placement, which validation put on the grid) in box order."""
        found = [parse_cell(where[b], self.rows, self.cols) for b in self.initial]
        cells = tuple(c for c in found if c is not None)
        if len(cells) != len(found):
            raise ValueError(f"a cell is not on the {self.rows}x{self.cols} grid")
        return cells


class BoxnetV2Plan(Plan):
    """The answer's states, each the (box, cell) pairs in written order, duplicates kept."""

    states: list[list[tuple[str, str]]]


def slide_problem(instance: BoxnetV2Instance) -> SlideProblem:
    return SlideProblem(instance.rows, instance.cols, instance.cells(instance.initial), instance.cells(instance.goal))


def _read_state(instance: BoxnetV2Instance, pairs: list[tuple[str, str]], i: int) -> tuple[Cell, ...] | Verdict:
    """One state as cells in box order, or the verdict of its first fault (canonical box names)."""
    names = {canonical_box(b): b for b in instance.initial}
    state: dict[str, str] = {}
    for box, cell in pairs:
        key = canonical_box(box)
        key = names.get(key, key)
        if key in state:
            return Verdict.fail("duplicate_box", f"state {i} names {key} twice", i)
        state[key] = cell
    missing = [b for b in instance.initial if b not in state]
    extra = [b for b in state if b not in instance.initial]
    if missing or extra:
        what = "; ".join(p for p in (f"missing {', '.join(missing)}" if missing else "",
                                      f"unknown {', '.join(extra)}" if extra else "") if p)
        return Verdict.fail("wrong_boxes", f"state {i} does not list exactly the boxes: {what}", i)
    cells = []
    for box in instance.initial:
        parsed = parse_cell(state[box], instance.rows, instance.cols)
        if parsed is None:
            return Verdict.fail("unknown_cell", f"state {i}: {box} is at {state[box]!r}, not a cell of the grid", i)
        cells.append(parsed)
    return tuple(cells)


def _transition(instance: BoxnetV2Instance, before: tuple[Cell, ...], after: tuple[Cell, ...], i: int) -> Verdict | None:
    """The fault of the step from state i - 1 to state i, if any."""
    leaving: dict[Cell, str] = {}
    for box, a, b in zip(instance.initial, before, after, strict=True):
        if a == b:
            continue
        if manhattan(a, b) != 1:
            return Verdict.fail("not_adjacent", f"state {i}: {box} jumps from {cell_name(a)} to {cell_name(b)}, "
                                "which are not adjacent", i)
        if a in leaving:
            return Verdict.fail("cell_conflict", f"state {i}: {leaving[a]} and {box} both leave {cell_name(a)} "
                                "in one step (one arm per cell)", i)
        leaving[a] = box
    return None


class BoxnetV2Tier(BaseModel):
    """One tier of the spec: the grid's size and the range the box count is drawn from."""

    model_config = ConfigDict(extra="forbid")

    rows: int = Field(gt=0)
    cols: int = Field(gt=0)
    min_boxes: int = Field(gt=0)
    max_boxes: int = Field(gt=0)


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.boxnet_v2 import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.boxnet_v2 import mutations

    return mutations.canonical_mutations


def _published() -> PublishedReader:
    from csp.tasks.boxnet_v2 import published

    return published


@register
class BoxnetV2(Task[BoxnetV2Instance, BoxnetV2Plan], ReplayableTask[BoxnetV2Instance, BoxnetV2Plan],
               MysteryTask[BoxnetV2Instance]):
    """BoxNet with answers as sequences of box-to-cell states."""

    name = "boxnet_v2"
    title = "BoxNet-v2"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, published=_published,
        # The texts the released evaluation hands its checker (csp/tasks/boxnet_v2/README.md, `paper`).
        paper_reading=PaperReading(script="run_Boxnet_v2_RoboSteer_test.py", judges_response=True, token_limit=8000, on_timeout="response"))
    instance_model = BoxnetV2Instance
    plan_model = BoxnetV2Plan
    tier_model = BoxnetV2Tier
    multi_robot = True
    step_limit = 40

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> BoxnetV2Instance:
        params = spec.tier_params(tier, BoxnetV2Tier)
        rows, cols = params.rows, params.cols
        rng = random.Random(seed)
        n = rng.randint(params.min_boxes, params.max_boxes)
        cells = [cell_name((r, c)) for r in range(rows) for c in range(cols)]
        boxes = [f"box{k + 1}" for k in range(n)]
        initial = dict(zip(boxes, rng.sample(cells, n), strict=True))
        goal = dict(zip(boxes, rng.sample(cells, n), strict=True))
        if initial == goal:
            raise RejectedInstance("every box already at its goal")  # a plan needs two states
        return BoxnetV2Instance(task=self.name, id=instance_id, tier=tier, seed=seed, rows=rows, cols=cols,
                                initial=initial, goal=goal)

    def symmetry_key(self, instance: BoxnetV2Instance) -> str:
        """The grid and the (initial, goal) cell pairs without the box names (boxes are only names)."""
        pairs = sorted((instance.initial[b], instance.goal[b]) for b in instance.initial)  # canonical cell names
        return repr((instance.rows, instance.cols, pairs))

    def mystery_vocabulary(self, instance: BoxnetV2Instance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "arm", "box", "cell", "grid", "move", "moving", "leaves"]

    def prompt(self, instance: BoxnetV2Instance) -> str:
        first = next(b for b in instance.initial if instance.initial[b] != instance.goal[b])
        start = instance.cells(instance.initial)
        k = list(instance.initial).index(first)
        goal_cell = instance.cells(instance.goal)[k]
        step = min(slide_problem(instance).neighbours(start[k]), key=lambda c: manhattan(c, goal_cell))
        second = dict(instance.initial)
        second[first] = cell_name(step)
        return "\n".join([
            f"A grid of {instance.rows} x {instance.cols} cells, named C{{row}},{{column}} and counted from 1 "
            f"(C1,1 to C{instance.rows},{instance.cols}). Two cells are adjacent when they share a side. "
            "Every cell holds one robot arm.",
            f"Boxes: {', '.join(instance.initial)}.",
            f"Initial state: {json.dumps(instance.initial)}",
            f"Goal state: {json.dumps(instance.goal)}",
            "",
            "Plan the boxes' moves as a list of states at successive time steps; each state maps every box "
            "to its cell. Rules:",
            "1. The first state is the initial state and the last state is the goal state.",
            "2. From one state to the next, each box stays in its cell or moves to an adjacent cell.",
            "3. An arm moves at most one box per step, so at most one box leaves any cell between two states. "
            "A cell may hold several boxes.",
            "4. A box at its goal cell stays on the grid (it still appears in every state).",
            "5. Use as few states as possible.",
            "",
            "Answer with the JSON list of states. For example, a plan could begin with these two states "
            f"(moving {first} one cell):",
            json.dumps([instance.initial, second]),
            "Surround the final answer (the whole list) with <<< and >>>.",
        ])

    def parse(self, text: str) -> BoxnetV2Plan | ParseError:
        states = read_steps(text, "states (objects mapping each box to a cell)")
        return states if isinstance(states, ParseError) else BoxnetV2Plan(states=states)

    def validate(self, instance: BoxnetV2Instance, plan: BoxnetV2Plan, scoring: Scoring = Scoring.STRICT) -> Verdict:
        if Scoring(scoring) is Scoring.PAPER:
            return paper.check(instance, f"<<<{self.format_answer(instance, plan)}>>>")
        if not plan.states:
            return Verdict.fail("empty_plan", "the plan has no states")
        previous: tuple[Cell, ...] | None = None
        for i, pairs in enumerate(plan.states):
            state = _read_state(instance, pairs, i)
            if isinstance(state, Verdict):
                return state
            if previous is None:
                if state != instance.cells(instance.initial):
                    return Verdict.fail("not_initial", "the first state is not the initial state", 0)
            else:
                fault = _transition(instance, previous, state, i)
                if fault is not None:
                    return fault
            previous = state
        if previous != instance.cells(instance.goal):
            wrong = [b for b, a, g in zip(instance.initial, previous or (), instance.cells(instance.goal), strict=True)
                     if a != g]
            return Verdict.fail("not_goal", f"the last state is not the goal state: {', '.join(wrong)} not at "
                                "their goals", len(plan.states) - 1)
        return Verdict.ok(f"all boxes at their goals in {len(plan.states)} states", cost=len(plan.states))

    def check_paper(self, instance: BoxnetV2Instance, text: str) -> Verdict:
        """The released checker on the raw response (csp.tasks.boxnet_v2.paper)."""
        return paper.check(instance, text)

    def solve(self, instance: BoxnetV2Instance, budget_s: float | None = None) -> Reference:
        start = time.perf_counter()
        result = solve_slide(slide_problem(instance), budget_s)
        boxes = list(instance.initial)
        plan = BoxnetV2Plan(states=[[(b, cell_name(c)) for b, c in zip(boxes, s, strict=True)] for s in result.positions])
        return Reference(answer=self.format_answer(instance, plan), cost=len(result.positions),
                         lower_bound=result.lower_bound + 1, bound_method=result.bound_method + " (states = steps + 1)",
                         proven=result.proven, solver=result.solver, seconds=round(time.perf_counter() - start, 4))

    def format_answer(self, instance: BoxnetV2Instance, plan: BoxnetV2Plan) -> str:
        states = ["{" + ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in s) + "}" for s in plan.states]
        return "[" + ", ".join(states) + "]"

    # -- incremental interface: a state is the tuple of box cells in box order ------------------
    def initial_state(self, instance: BoxnetV2Instance) -> tuple[Cell, ...]:
        return instance.cells(instance.initial)

    def legal_actions(self, instance: BoxnetV2Instance, state: tuple[Cell, ...]) -> list[Action]:
        problem = slide_problem(instance)
        out = []
        for box, cell in zip(instance.initial, state, strict=True):
            for nb in problem.neighbours(cell):
                out.append(Action(text=f"move {box} from {cell_name(cell)} to {cell_name(nb)}",
                                  robot=f"Arm{cell_name(cell)}", data=(box, cell_name(nb))))
        return out

    def apply_step(self, instance: BoxnetV2Instance, state: tuple[Cell, ...], actions: list[Action]) -> tuple[Cell, ...]:
        boxes = list(instance.initial)
        new = list(state)
        moved: set[str] = set()
        for action in actions:
            box, dest = action.data if isinstance(action.data, tuple | list) and len(action.data) == 2 else (None, None)
            if box not in boxes:
                raise IllegalAction("wrong_boxes", f"{action.text!r} names no box of this instance")
            if box in moved:
                raise IllegalAction("cell_conflict", f"{box} is moved twice in one step")
            k = boxes.index(box)
            cell = parse_cell(str(dest), instance.rows, instance.cols)
            if cell is None:
                raise IllegalAction("unknown_cell", f"{dest!r} is not a cell of the grid")
            if action.robot != f"Arm{cell_name(state[k])}":
                raise IllegalAction("cell_conflict", f"{action.robot} cannot move {box}: it is in {cell_name(state[k])}")
            moved.add(box)
            new[k] = cell
        fault = _transition(instance, state, tuple(new), 1)
        if fault is not None:
            raise IllegalAction(fault.code, fault.message.removeprefix("state 1: "))
        return tuple(new)

    def is_goal(self, instance: BoxnetV2Instance, state: tuple[Cell, ...]) -> bool:
        return tuple(state) == instance.cells(instance.goal)

    def distance_to_goal(self, instance: BoxnetV2Instance, state: tuple[Cell, ...]) -> float:
        return float(sum(manhattan(a, g) for a, g in zip(state, instance.cells(instance.goal), strict=True)))

    def assemble(self, instance: BoxnetV2Instance, steps: list[list[Action]]) -> str:
        state = self.initial_state(instance)
        states = [state]
        for step in steps:
            state = self.apply_step(instance, state, step)
            states.append(state)
        boxes = list(instance.initial)
        plan = BoxnetV2Plan(states=[[(b, cell_name(c)) for b, c in zip(boxes, s, strict=True)] for s in states])
        return self.format_answer(instance, plan)

    def describe_state(self, instance: BoxnetV2Instance, state: tuple[Cell, ...]) -> str:
        goal = instance.cells(instance.goal)
        return "; ".join(f"{b} at {cell_name(c)}" + (" (goal)" if c == g else f" (goal {cell_name(g)})")
                         for b, c, g in zip(instance.initial, state, goal, strict=True))

    def plan_steps(self, instance: BoxnetV2Instance, plan: BoxnetV2Plan) -> list[list[Action]]:
        """Each change between consecutive answer states as one move per moved box."""
        steps = []
        for before, after in zip(plan.states, plan.states[1:], strict=False):
            was, now = dict(before), dict(after)
            steps.append([Action(text=f"move {box} from {was[box]} to {now[box]}", robot=f"Arm{was[box]}",
                                 data=(box, now[box])) for box in instance.initial if was.get(box) != now.get(box)])
        return steps
