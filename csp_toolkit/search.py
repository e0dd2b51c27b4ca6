"""Graph search over a user-given successor function: BFS, uniform-cost, A* and IDA*, with node limits.

States must be hashable. `successors(state)` yields next states (BFS) or `(next_state, step_cost)`
pairs (the weighted searches); `is_goal(state)` says when to stop. Every search returns a
`SearchResult`: the path of states from the start to a goal (None when none was found), its cost,
the number of expanded nodes and whether the node limit stopped the search.
"""

from __future__ import annotations

import heapq
import itertools
from collections import deque
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass

State = Hashable


@dataclass(frozen=True)
class SearchResult:
    """The outcome of a search: `path` (start..goal states) or None, `cost`, `expanded`, `limit_hit`."""

    path: list[State] | None
    cost: float
    expanded: int
    limit_hit: bool = False

    @property
    def found(self) -> bool:
        """True when a goal was reached."""
        return self.path is not None


def _path(parents: dict[State, State | None], goal: State) -> list[State]:
    path = [goal]
    while parents[path[-1]] is not None:
        path.append(parents[path[-1]])
    return path[::-1]


def bfs(start: State, successors: Callable[[State], Iterable[State]], is_goal: Callable[[State], bool], *,
        max_nodes: int = 1_000_000) -> SearchResult:
    """Breadth-first search: fewest steps; `successors(s)` yields next states."""
    parents: dict[State, State | None] = {start: None}
    frontier = deque([start])
    expanded = 0
    while frontier:
        state = frontier.popleft()
        if is_goal(state):
            path = _path(parents, state)
            return SearchResult(path, float(len(path) - 1), expanded)
        if expanded >= max_nodes:
            return SearchResult(None, float("inf"), expanded, limit_hit=True)
        expanded += 1
        for nxt in successors(state):
            if nxt not in parents:
                parents[nxt] = state
                frontier.append(nxt)
    return SearchResult(None, float("inf"), expanded)


def astar(start: State, successors: Callable[[State], Iterable[tuple[State, float]]],
          is_goal: Callable[[State], bool], heuristic: Callable[[State], float] | None = None, *,
          max_nodes: int = 1_000_000) -> SearchResult:
    """A* search: least total cost when `heuristic` never overestimates; `successors(s)` yields (state, cost)."""
    h = heuristic or (lambda _s: 0.0)
    tie = itertools.count()  # states need not be comparable: ties break by insertion order
    best: dict[State, float] = {start: 0.0}
    parents: dict[State, State | None] = {start: None}
    frontier: list[tuple[float, int, float, State]] = [(h(start), next(tie), 0.0, start)]
    closed: set[State] = set()
    expanded = 0
    while frontier:
        _, _, g, state = heapq.heappop(frontier)
        if state in closed or g > best.get(state, float("inf")):
            continue
        if is_goal(state):
            return SearchResult(_path(parents, state), g, expanded)
        if expanded >= max_nodes:
            return SearchResult(None, float("inf"), expanded, limit_hit=True)
        closed.add(state)
        expanded += 1
        for nxt, step in successors(state):
            if step < 0:
                raise ValueError("step costs must be non-negative")
            cost = g + step
            if cost < best.get(nxt, float("inf")):
                best[nxt] = cost
                parents[nxt] = state
                closed.discard(nxt)  # an inconsistent heuristic may need a state re-opened
                heapq.heappush(frontier, (cost + h(nxt), next(tie), cost, nxt))
    return SearchResult(None, float("inf"), expanded)


def uniform_cost(start: State, successors: Callable[[State], Iterable[tuple[State, float]]],
                 is_goal: Callable[[State], bool], *, max_nodes: int = 1_000_000) -> SearchResult:
    """Uniform-cost (Dijkstra) search: least total cost; `successors(s)` yields (state, cost)."""
    return astar(start, successors, is_goal, None, max_nodes=max_nodes)


def ida_star(start: State, successors: Callable[[State], Iterable[tuple[State, float]]],
             is_goal: Callable[[State], bool], heuristic: Callable[[State], float] | None = None, *,
             max_nodes: int = 1_000_000) -> SearchResult:
    """Iterative-deepening A*: A*'s optimal cost in memory linear in the depth; counts nodes over all passes."""
    h = heuristic or (lambda _s: 0.0)
    expanded = 0
    path = [start]
    on_path = {start}

    def dfs(g: float, bound: float) -> float | str:
        nonlocal expanded
        state = path[-1]
        f = g + h(state)
        if f > bound:
            return f
        if is_goal(state):
            return "found"
        if expanded >= max_nodes:
            return "limit"
        expanded += 1
        smallest = float("inf")
        for nxt, step in successors(state):
            if nxt in on_path:
                continue  # no cycles along the current path
            path.append(nxt)
            on_path.add(nxt)
            outcome = dfs(g + step, bound)
            if isinstance(outcome, str):  # "found" or "limit": stop the whole search
                return outcome
            path.pop()
            on_path.discard(nxt)
            smallest = min(smallest, outcome)
        return smallest

    bound = h(start)
    while True:
        outcome = dfs(0.0, bound)
        if outcome == "found":
            cost = _path_cost(path, successors)
            return SearchResult(list(path), cost, expanded)
        if isinstance(outcome, str):  # "limit"
            return SearchResult(None, float("inf"), expanded, limit_hit=True)
        if outcome == float("inf"):
            return SearchResult(None, float("inf"), expanded)
        bound = outcome  # the next f-bound to try


def _path_cost(path: list[State], successors: Callable[[State], Iterable[tuple[State, float]]]) -> float:
    total = 0.0
    for a, b in zip(path, path[1:], strict=False):
        total += min(cost for nxt, cost in successors(a) if nxt == b)
    return total


def grid_neighbours(cell: tuple[int, int], rows: int, cols: int,
                    blocked: Iterable[tuple[int, int]] = ()) -> list[tuple[int, int]]:
    """The 4-connected neighbours of `cell` inside a rows x cols grid, skipping `blocked` cells."""
    walls = set(blocked)
    r, c = cell
    out = []
    for nr, nc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
        if 0 <= nr < rows and 0 <= nc < cols and (nr, nc) not in walls:
            out.append((nr, nc))
    return out
