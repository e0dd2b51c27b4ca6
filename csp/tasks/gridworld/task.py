"""Gridworld: one robot on a grid of cells `C{r},{c}` must visit every goal cell, avoiding obstacles.

Answer: a JSON list of cells, the first being the start; each next cell is a 4-neighbour of the
previous one (staying in place is not a move), never an obstacle and never off the grid; every
goal appears somewhere in the list. Cost: the number of moves (list length minus one).

Canonical reading (strict): every cell name, of the answer and of the instance alike, is read
into its integer (row, column) before any rule runs, and every rule compares those integers. A
name is read after Unicode NFKC normalisation (full-width digits, letters and commas become
ASCII), with any case of `C`, spaces around the numbers and the comma, and zero padding:
`C2,3`, `c2,3`, `C2, 3`, `C02,03` and `Ｃ２，３` are one cell. Anything else is `bad_cell_name`.

Validator codes, checked in this order (the first violation is reported; `step` is the 0-based
index in the list of the offending cell):
- `empty_plan`: the list is empty.
- `bad_cell_name`: an entry is not of the form `C{r},{c}` with integers r, c.
- `off_grid`: an entry names a cell outside the rows x cols grid.
- `wrong_start`: the first cell is not the start cell.
- `stayed_in_place`: a cell repeats the previous one (staying is not a move).
- `not_adjacent`: a cell is not a 4-neighbour of the previous one.
- `obstacle`: a cell is an obstacle.
- `goals_missed`: the walk ends with goals never visited.
Parse failures (no list, entries that are not strings) arrive as `malformed` / `wrong_type`.

Scorings: `paper` is the released checker (csp.tasks.gridworld.paper): the whole response
through `ast.literal_eval`, else the *first* `<<<...>>>` span, and the same rules on the cell
names exactly as written, so there only the canonical spelling `C{r},{c}` is a cell. On a plan
in canonical spelling both scorings agree (the published codes are coarser: a stay or a bad name
is `not_adjacent` there).

Reference solver (exact): BFS distances between the start and every goal on the obstacle-free
cells, then a subset DP over goals (Held-Karp for an open path). Optimality: list the goals in
the order an optimal walk first visits them, g1..gk; the walk contains a sub-walk from the start
to g1 and from each g_i to g_{i+1}, each at least the BFS distance, so its cost is at least
d(s, g1) + sum d(g_i, g_{i+1}); the DP minimises exactly that sum over all orders, and
concatenating shortest paths attains it. So DP value = lower bound = cost.
"""

from __future__ import annotations

import json
import random
import re
import time
from itertools import combinations

import networkx as nx
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from csp.tasks.base import (
    Action,
    FamilyOffers,
    IllegalAction,
    Instance,
    MysteryTask,
    PaperReading,
    ParseError,
    Plan,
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
from csp.tasks.gridworld import paper
from csp.tasks.offers import Drawing, MutationHook, PddlEncoding, PublishedReader
from csp.tasks.parsing import canonical_text, first_json_value, read_int

_CELL = re.compile(r"^\s*[Cc]\s*(-?[0-9]+)\s*,\s*(-?[0-9]+)\s*$")


class GridworldInstance(Instance):
    """A grid, its obstacle and goal cells and the robot's start cell (cells named `C{r},{c}`, 1-based)."""

    rows: int = Field(gt=0)
    cols: int = Field(gt=0)
    obstacles: list[str]
    goals: list[str]
    start: str


class GridworldPlan(Plan):
    """The walk as the list of cell names the robot occupies, start first."""

    cells: list[str]


class GridworldTier(BaseModel):
    """One tier of the spec: the grid's size and how many goals and obstacles are drawn."""

    model_config = ConfigDict(extra="forbid")

    rows: int = Field(gt=0)
    cols: int = Field(gt=0)
    goals: int = Field(gt=0)
    obstacles: int = Field(ge=0)


def cell_name(r: int, c: int) -> str:
    return f"C{r},{c}"


def parse_cell(name: str) -> tuple[int, int] | None:
    """The canonical (row, col) of a cell name in any spelling the task reads, or None."""
    match = _CELL.match(canonical_text(name)) if isinstance(name, str) else None
    return (read_int(match.group(1)), read_int(match.group(2))) if match else None


def _is_cell_list(value: object) -> bool:
    return isinstance(value, list) and all(isinstance(cell, str) for cell in value)


def free_graph(instance: GridworldInstance) -> nx.Graph:
    """The 4-neighbour graph of the cells that are not obstacles, nodes named `C{r},{c}`."""
    grid = nx.grid_2d_graph(instance.rows, instance.cols)
    graph = nx.relabel_nodes(grid, {(r, c): cell_name(r + 1, c + 1) for r, c in grid.nodes})
    graph.remove_nodes_from(instance.obstacles)
    return graph


def optimal_walk(instance: GridworldInstance) -> list[str]:
    """A shortest walk from the start through every goal (BFS distances + Held-Karp over goals)."""
    graph = free_graph(instance)
    points = [instance.start, *instance.goals]
    dist = {p: nx.single_source_shortest_path_length(graph, p) for p in points}
    k = len(instance.goals)
    # best[(mask, j)]: shortest walk from the start that has visited the goals in mask, ending at goal j.
    best: dict[tuple[int, int], tuple[int, int]] = {}
    for j in range(k):
        best[(1 << j, j)] = (dist[instance.start][instance.goals[j]], -1)
    for size in range(2, k + 1):
        for subset in combinations(range(k), size):
            mask = sum(1 << j for j in subset)
            for j in subset:
                prev_mask = mask & ~(1 << j)
                best[(mask, j)] = min(
                    (best[(prev_mask, i)][0] + dist[instance.goals[i]][instance.goals[j]], i)
                    for i in subset
                    if i != j
                )
    full = (1 << k) - 1
    last = min(range(k), key=lambda j: (best[(full, j)][0], j))
    order: list[int] = []
    mask, j = full, last
    while j != -1:
        order.append(j)
        mask, j = mask & ~(1 << j), best[(mask, j)][1]
    walk = [instance.start]
    for j in reversed(order):
        walk += nx.shortest_path(graph, walk[-1], instance.goals[j])[1:]
    return walk


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.gridworld import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.gridworld import mutations

    return mutations.canonical_mutations


def _published() -> PublishedReader:
    from csp.tasks.gridworld import published

    return published


def _pddl_encoding() -> PddlEncoding:
    from csp.tasks.gridworld import pddl

    return pddl.ENCODING


@register
class Gridworld(Task[GridworldInstance, GridworldPlan], ReplayableTask[GridworldInstance, GridworldPlan],
                MysteryTask[GridworldInstance]):
    """Visit every goal cell of a grid with obstacles, in the fewest moves."""

    name = "gridworld"
    title = "Gridworld"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, published=_published, pddl_encoding=_pddl_encoding,
        # The texts the released evaluation hands its checker (csp/tasks/gridworld/README.md, `paper`).
        paper_reading=PaperReading(script="run_Gridworld_RoboSteer_test.py", judges_response=True, token_limit=8000, on_timeout="response"),
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=4, success_pct={
            "csp": 63.6, "only_question": 20.0, "code_answer": 46.7, "code_interpreter": 30.8,
            "saycan": 17.9, "hmas2": 26.4, "csp_no_complexity": 55.0, "csp_no_checker": 58.6}))
    instance_model = GridworldInstance
    plan_model = GridworldPlan
    tier_model = GridworldTier
    step_limit = 60

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> GridworldInstance:
        params = spec.tier_params(tier, GridworldTier)
        rng = random.Random(seed)
        cells = [(r, c) for r in range(1, params.rows + 1) for c in range(1, params.cols + 1)]
        drawn = rng.sample(cells, params.obstacles + params.goals + 1)
        obstacles = sorted(drawn[: params.obstacles])
        goals = sorted(drawn[params.obstacles : params.obstacles + params.goals])
        start = drawn[-1]
        instance = GridworldInstance(
            task=self.name,
            id=instance_id,
            tier=tier,
            seed=seed,
            rows=params.rows,
            cols=params.cols,
            obstacles=[cell_name(*c) for c in obstacles],
            goals=[cell_name(*c) for c in goals],
            start=cell_name(*start),
        )
        reachable = nx.node_connected_component(free_graph(instance), instance.start)
        if not set(instance.goals) <= reachable:
            raise RejectedInstance("a goal is cut off from the start")
        return instance

    def symmetry_key(self, instance: GridworldInstance) -> str:
        """The grid, the start and the obstacle and goal cells as sets (their listing order is no part
        of the problem); one robot, so nothing else to rename. Instance cells are canonical names."""
        return repr((instance.rows, instance.cols, instance.start, sorted(instance.obstacles), sorted(instance.goals)))

    def mystery_vocabulary(self, instance: GridworldInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "grid", "cell", "obstacle", "goal", "start", "starting", "move", "visit", "occupies", "enter"]

    def prompt(self, instance: GridworldInstance) -> str:
        return (
            f"A robot moves on a grid of {instance.rows} rows and {instance.cols} columns. Cell names are "
            f"C{{row}},{{column}}, 1-based: C1,1 is the top-left cell and C{instance.rows},{instance.cols} "
            f"the bottom-right one.\n"
            f"Obstacles (never enter them): {', '.join(instance.obstacles) or 'none'}\n"
            f"Goals (visit each at least once, in any order): {', '.join(instance.goals)}\n"
            f"Start: {instance.start}\n\n"
            "Rules:\n"
            "- Each move goes to a cell that shares a side with the current one (up, down, left or right); "
            "staying in place is not a move, and the robot never leaves the grid.\n"
            "- Use as few moves as you can.\n\n"
            "Answer with a JSON list of cell names: every cell the robot occupies, in order, starting with "
            "the start cell. Wrap the final answer in <<< and >>>. For example, on a 2 x 2 grid with no "
            'obstacles, start C1,1 and goal C2,2, a valid answer is <<<["C1,1", "C1,2", "C2,2"]>>>.'
        )

    def parse(self, text: str) -> GridworldPlan | ParseError:
        try:
            value = first_json_value(text, accept=_is_cell_list)
        except ValueError as exc:
            return ParseError(code="malformed", message=f"no JSON list of cells found: {exc}")
        except Exception as exc:  # a parser turns any text into a verdict
            return ParseError(code="malformed", message=f"unreadable answer: {type(exc).__name__}")
        if not isinstance(value, list | tuple):
            return ParseError(code="wrong_type", message="the answer must be a JSON list of cell names")
        if not all(isinstance(cell, str) for cell in value):
            bad = next(cell for cell in value if not isinstance(cell, str))
            return ParseError(code="wrong_type", message=f"every entry must be a cell name string, got {bad!r}")
        try:
            return GridworldPlan(cells=list(value))
        except ValidationError as exc:  # defensive: the checks above should make this unreachable
            return ParseError(code="wrong_type", message=str(exc).splitlines()[0])

    def validate(
        self, instance: GridworldInstance, plan: GridworldPlan, scoring: Scoring = Scoring.STRICT
    ) -> Verdict:
        if Scoring(scoring) is Scoring.PAPER:
            return paper.check(instance, self.format_answer(instance, plan))
        if not plan.cells:
            return Verdict.fail("empty_plan", "the plan is empty; it must start at " + instance.start)
        # Canonical values first: every rule below compares integer (row, col) pairs only.
        cells: list[tuple[int, int]] = []
        for i, name in enumerate(plan.cells):
            rc = parse_cell(name)
            if rc is None:
                return Verdict.fail("bad_cell_name", f"entry {i} {name!r} is not a cell name C{{row}},{{col}}", i)
            if not (1 <= rc[0] <= instance.rows and 1 <= rc[1] <= instance.cols):
                return Verdict.fail(
                    "off_grid", f"entry {i} {cell_name(*rc)} is outside the {instance.rows} x {instance.cols} grid", i
                )
            cells.append(rc)
        start = parse_cell(instance.start)
        obstacles = {parse_cell(o) for o in instance.obstacles}
        goals = [(g, parse_cell(g)) for g in instance.goals]
        if cells[0] != start:
            return Verdict.fail("wrong_start", f"the plan starts at {cell_name(*cells[0])}, not at the start "
                                f"{instance.start}", 0)
        for i in range(1, len(cells)):
            (r0, c0), (r1, c1) = cells[i - 1], cells[i]
            here = cell_name(r1, c1)
            if (r0, c0) == (r1, c1):
                return Verdict.fail("stayed_in_place", f"move {i} stays at {here}; staying in place is not a move", i)
            if abs(r0 - r1) + abs(c0 - c1) != 1:
                return Verdict.fail("not_adjacent", f"move {i} jumps from {cell_name(r0, c0)} to {here}, "
                                    "not a neighbour", i)
            if (r1, c1) in obstacles:
                return Verdict.fail("obstacle", f"move {i} enters the obstacle {here}", i)
        visited = set(cells)
        missed = [name for name, rc in goals if rc not in visited]
        if missed:
            return Verdict.fail("goals_missed", f"goals never visited: {', '.join(missed)}", len(cells) - 1)
        return Verdict.ok(cost=float(len(cells) - 1))

    def check_paper(self, instance: GridworldInstance, text: str) -> Verdict:
        """The released checker on the raw response (csp.tasks.gridworld.paper)."""
        return paper.check(instance, text)

    def solve(self, instance: GridworldInstance, budget_s: float | None = None) -> Reference:
        began = time.perf_counter()
        walk = optimal_walk(instance)
        cost = float(len(walk) - 1)
        return Reference(
            answer=self.format_answer(instance, GridworldPlan(cells=walk)),
            cost=cost,
            lower_bound=cost,
            bound_method="exact: BFS distances + subset DP over goals (Held-Karp, open path)",
            proven=True,
            solver="bfs+held-karp",
            seconds=time.perf_counter() - began,
        )

    def format_answer(self, instance: GridworldInstance, plan: GridworldPlan) -> str:
        return json.dumps(plan.cells)

    # -- incremental interface: state = (current cell, sorted tuple of goals visited) ------------
    def initial_state(self, instance: GridworldInstance) -> tuple[str, tuple[str, ...]]:
        return instance.start, tuple(sorted({instance.start} & set(instance.goals)))

    def legal_actions(self, instance: GridworldInstance, state: tuple[str, tuple[str, ...]]) -> list[Action]:
        here = parse_cell(state[0])
        assert here is not None
        obstacles = set(instance.obstacles)
        actions = []
        for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
            r, c = here[0] + dr, here[1] + dc
            name = cell_name(r, c)
            if 1 <= r <= instance.rows and 1 <= c <= instance.cols and name not in obstacles:
                actions.append(Action(text=name, robot="robot", data=name))
        return actions

    def apply_step(
        self, instance: GridworldInstance, state: tuple[str, tuple[str, ...]], actions: list[Action]
    ) -> tuple[str, tuple[str, ...]]:
        if len(actions) != 1:
            raise IllegalAction("one_move_per_step", f"the robot makes exactly one move per step, got {len(actions)}")
        target = str(actions[0].data if actions[0].data is not None else actions[0].text)
        # Judge the single move with the same rules as a whole plan, as if it began at the current cell.
        here = instance.model_copy(update={"start": state[0]})
        verdict = self.validate(here, GridworldPlan(cells=[state[0], target]))
        if not verdict.valid and verdict.code != "goals_missed":
            raise IllegalAction(verdict.code, verdict.message)
        visited = set(state[1]) | ({target} & set(instance.goals))
        return target, tuple(sorted(visited))

    def is_goal(self, instance: GridworldInstance, state: tuple[str, tuple[str, ...]]) -> bool:
        return set(instance.goals) <= set(state[1])

    def distance_to_goal(self, instance: GridworldInstance, state: tuple[str, tuple[str, ...]]) -> float:
        # Admissible: reach the nearest unvisited goal, then at least one move per other unvisited goal.
        left = [g for g in instance.goals if g not in state[1]]
        if not left:
            return 0.0
        dist = nx.single_source_shortest_path_length(free_graph(instance), state[0])
        return float(min(dist.get(g, 10**6) for g in left) + len(left) - 1)

    def assemble(self, instance: GridworldInstance, steps: list[list[Action]]) -> str:
        cells = [instance.start] + [str(a.data if a.data is not None else a.text) for step in steps for a in step]
        return json.dumps(cells)

    def describe_state(self, instance: GridworldInstance, state: tuple[str, tuple[str, ...]]) -> str:
        left = [g for g in instance.goals if g not in state[1]]
        return f"robot at {state[0]}; goals still to visit: {', '.join(left) or 'none'}"

    def plan_steps(self, instance: GridworldInstance, plan: GridworldPlan) -> list[list[Action]]:
        """The walk as one move per step (the start cell is not a move)."""
        return [[Action(text=c, robot="robot", data=c)] for c in plan.cells[1:]]
