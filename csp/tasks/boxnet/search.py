"""Optimal BoxNet plans: fewest steps, then fewest actions, by a greedy bound check and lexicographic A*.

A box at Manhattan distance d from its target needs d pushes and one final action, one per step,
so max over boxes of (d + 1) bounds the steps and the sum of (d + 1) bounds the actions. Both
drop by at most 1 (resp. the step's action count) per step, so the pair is a consistent
heuristic for the lexicographic cost (steps, actions) and A* over joint box positions returns the
lexicographic optimum. Boxes interact only through the one-action-per-arm rule, so a greedy
schedule along shortest paths usually meets the bound, which proves it optimal without search.
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass
from itertools import product

Square = tuple[int, int]
State = tuple[Square | None, ...]
# One joint step: (box index, arm square, destination square or None for "into the target").
Step = list[tuple[int, Square, Square | None]]


@dataclass(frozen=True)
class GridProblem:
    """Grid size, colour names and per box (same index) its start and target squares."""

    rows: int
    cols: int
    colours: tuple[str, ...]
    boxes: tuple[Square, ...]
    targets: tuple[Square, ...]

    def distance(self, k: int, where: Square | None) -> int:
        """Actions box k still needs from `where` (pushes plus the final one); 0 once it is done."""
        if where is None:
            return 0
        t = self.targets[k]
        return abs(where[0] - t[0]) + abs(where[1] - t[1]) + 1

    def neighbours(self, sq: Square) -> list[Square]:
        r, c = sq
        cand = ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1))
        return [(a, b) for a, b in cand if 0 <= a < self.rows and 0 <= b < self.cols]


@dataclass
class SearchResult:
    """A plan with its step lower bound and whether the bound is met."""

    steps: list[Step]
    lower_bound: int
    proven: bool
    bound_method: str
    solver: str


def _bound(problem: GridProblem, state: State) -> tuple[int, int]:
    d = [problem.distance(k, w) for k, w in enumerate(state)]
    return max(d, default=0), sum(d)


def _toward(problem: GridProblem, k: int, where: Square) -> Square | None:
    t = problem.targets[k]
    if where == t:
        return None
    if where[0] != t[0]:
        return (where[0] + (1 if t[0] > where[0] else -1), where[1])
    return (where[0], where[1] + (1 if t[1] > where[1] else -1))


def greedy(problem: GridProblem) -> list[Step]:
    """Each step, every arm advances the box in its square that has the most actions left."""
    state: list[Square | None] = list(problem.boxes)
    steps: list[Step] = []
    while any(w is not None for w in state):
        by_square: dict[Square, int] = {}
        for k, where in enumerate(state):
            if where is None:
                continue
            best = by_square.get(where)
            if best is None or problem.distance(k, where) > problem.distance(best, where):
                by_square[where] = k
        step: Step = []
        for arm, k in sorted(by_square.items()):
            dest = _toward(problem, k, arm)
            step.append((k, arm, dest))
        for k, _arm, dest in step:
            state[k] = dest
        steps.append(step)
    return steps


def _successors(problem: GridProblem, state: State) -> list[tuple[Step, State]]:
    options: dict[Square, list[tuple[int, Square, Square | None] | None]] = {}
    for k, where in enumerate(state):
        if where is None:
            continue
        opts = options.setdefault(where, [None])
        opts.extend((k, where, dest) for dest in problem.neighbours(where))
        if problem.targets[k] == where:
            opts.append((k, where, None))
    out = []
    for combo in product(*options.values()):
        step = [a for a in combo if a is not None]
        if not step:
            continue
        new = list(state)
        for k, _arm, dest in step:
            new[k] = dest
        out.append((step, tuple(new)))
    return out


def astar(problem: GridProblem, deadline: float) -> tuple[list[Step] | None, int]:
    """Lexicographic A* on (steps, actions); the plan (None if the deadline passed) and the best step bound."""
    start: State = tuple(problem.boxes)
    h = _bound(problem, start)
    # The counter breaks ties before states are compared (None and squares do not order).
    frontier: list[tuple[int, int, int, int, int, State]] = [(h[0], h[1], 0, 0, 0, start)]
    best: dict[State, tuple[int, int]] = {start: (0, 0)}
    parent: dict[State, tuple[State, Step]] = {}
    floor = h[0]
    expanded = pushed = 0
    while frontier:
        fs, _fa, gs, ga, _n, state = heapq.heappop(frontier)
        if best.get(state) != (gs, ga):
            continue
        floor = max(floor, fs)
        if all(w is None for w in state):
            steps: list[Step] = []
            while state in parent:
                state, step = parent[state]
                steps.append(step)
            return steps[::-1], gs
        expanded += 1
        if expanded % 512 == 0 and time.perf_counter() > deadline:
            return None, floor
        for step, nxt in _successors(problem, state):
            g = (gs + 1, ga + len(step))
            if nxt in best and best[nxt] <= g:
                continue
            best[nxt] = g
            parent[nxt] = (state, step)
            hs, ha = _bound(problem, nxt)
            pushed += 1
            heapq.heappush(frontier, (g[0] + hs, g[1] + ha, g[0], g[1], pushed, nxt))
    raise ValueError("BoxNet instance has no plan")  # unreachable: the grid is connected


def solve_boxnet(problem: GridProblem, budget_s: float | None = None) -> SearchResult:
    """Fewest steps (then fewest actions), proven by the bound or by exhausted A*; greedy if out of time."""
    deadline = time.perf_counter() + (budget_s if budget_s is not None else 3600.0)
    bound, _ = _bound(problem, tuple(problem.boxes))
    plan = greedy(problem)
    if len(plan) == bound:
        return SearchResult(plan, bound, True, "max over boxes of (Manhattan distance + 1), met by a greedy plan",
                            "greedy+bound")
    found, floor = astar(problem, deadline)
    if found is None:
        return SearchResult(plan, floor, len(plan) == floor,
                            "A* stopped at the time budget: least f-value of the open list", "greedy")
    return SearchResult(found, len(found), True,
                        "lexicographic A* (steps, actions) with consistent bound max/sum of (distance + 1), "
                        "search exhausted below the optimum", "astar")
