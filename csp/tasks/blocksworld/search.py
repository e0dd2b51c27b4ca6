"""Fewest-move Blocksworld planning on a fixed set of stacks: A* with an admissible move-count bound.

Blocks are small ints, a state is a tuple of stacks (tuples, bottom to top). The lower bound
counts one move for every block not yet in its final position, one more for each block that
provably moves twice (it sits on its own goal stack above a wrong block, or above a block that
must be final beneath it), and one more per vertex-disjoint cycle of "must move before"
constraints among the remaining single-move blocks (the deadlocks of Gupta & Nau).
"""

from __future__ import annotations

import heapq
import time
from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass, field

State = tuple[tuple[int, ...], ...]
Move = tuple[int, int, int]  # (block, source stack index, destination stack index)


@dataclass
class SearchResult:
    """Outcome of a search: a plan (moves), its length, the best lower bound and whether they meet."""

    moves: list[Move] | None
    cost: int | None
    lower_bound: int
    proven: bool
    expanded: int = 0
    seconds: float = 0.0
    notes: dict[str, float] = field(default_factory=dict)


class Heuristic:
    """The admissible move-count lower bound for one goal, with per-stack caches."""

    def __init__(self, goal: State, n_blocks: int) -> None:
        self.goal = goal
        self.gstack = [0] * n_blocks
        for s, stack in enumerate(goal):
            for b in stack:
                self.gstack[b] = s
        self._stack_caches: list[dict[tuple[int, ...], tuple[int, tuple[int, ...]]]] = [{} for _ in goal]
        self._cycle_cache: dict[tuple[tuple[int, ...], ...], int] = {}

    def stack_part(self, s: int, st: tuple[int, ...]) -> tuple[int, tuple[int, ...]]:
        """Moves forced by one stack alone, and its misplaced blocks that may move only once."""
        hit = self._stack_caches[s].get(st)
        if hit is not None:
            return hit
        gs = self.goal[s]
        gstack = self.gstack
        m = 0
        limit = min(len(st), len(gs))
        while m < limit and st[m] == gs[m]:
            m += 1
        cost = 0
        singles: list[int] = []
        for p in range(m, len(st)):
            x = st[p]
            gx = gstack[x]
            cost += 1
            # Leaving its goal stack and coming back are two different moves.
            if gx == s:
                cost += 1
                continue
            # A misplaced block below x that belongs under x in the goal: x leaves before it, lands after.
            if any(gstack[y] == gx and y < x for y in st[m:p]):
                cost += 1
                continue
            singles.append(x)
        hit = (cost, tuple(singles))
        self._stack_caches[s][st] = hit
        return hit

    def cycles(self, singles: tuple[tuple[int, ...], ...]) -> int:
        """Vertex-disjoint cycles of precedence among single-move candidates (each costs a move)."""
        hit = self._cycle_cache.get(singles)
        if hit is not None:
            return hit
        nodes: list[tuple[int, int, int, int]] = []  # (block, current stack, height index, goal stack)
        for s, blocks in enumerate(singles):
            for i, b in enumerate(blocks):
                nodes.append((b, s, i, self.gstack[b]))
        n = len(nodes)
        succ = [0] * n
        for i, (a, sa, ia, ga) in enumerate(nodes):
            mask = 0
            for j, (b, sb, ib, gb) in enumerate(nodes):
                if i == j:
                    continue
                # a must move before b: a is above b, or a sits on b's goal stack, or a is under b in the goal.
                if (sa == sb and ia > ib) or sa == gb or (ga == gb and a < b):
                    mask |= 1 << j
            succ[i] = mask
        count = _disjoint_cycles(succ, (1 << n) - 1) if n >= 2 else 0
        self._cycle_cache[singles] = count
        return count

    def __call__(self, state: State) -> int:
        """The bound for `state`: per-stack forced moves plus one move per disjoint deadlock cycle."""
        total = 0
        singles = []
        busy = 0
        caches = self._stack_caches
        for s, st in enumerate(state):
            hit = caches[s].get(st)
            if hit is None:
                hit = self.stack_part(s, st)
            total += hit[0]
            if hit[1]:
                busy += 1
            singles.append(hit[1])
        if busy >= 2:
            key = tuple(singles)
            cyc = self._cycle_cache.get(key)
            total += self.cycles(key) if cyc is None else cyc
        return total


def _disjoint_cycles(succ: list[int], alive: int) -> int:
    """Greedy packing of shortest vertex-disjoint cycles: a valid lower bound on a feedback vertex set."""
    count = 0
    while True:
        best: list[int] | None = None
        for v in range(len(succ)):
            if not alive >> v & 1:
                continue
            cycle = _shortest_cycle(succ, alive, v)
            if cycle is not None and (best is None or len(cycle) < len(best)):
                best = cycle
                if len(best) == 2:
                    break
        if best is None:
            return count
        count += 1
        for v in best:
            alive &= ~(1 << v)


def _shortest_cycle(succ: list[int], alive: int, start: int) -> list[int] | None:
    """A shortest cycle through `start` among `alive` vertices (breadth-first), or None."""
    parent = {start: -1}
    queue = deque([start])
    while queue:
        u = queue.popleft()
        nxt = succ[u] & alive
        if nxt >> start & 1:
            path = [u]
            while parent[path[-1]] != -1:
                path.append(parent[path[-1]])
            return path
        while nxt:
            low = nxt & -nxt
            w = low.bit_length() - 1
            nxt ^= low
            if w not in parent:
                parent[w] = u
                queue.append(w)
    return None


def successors(state: State) -> Iterator[tuple[Move, State]]:
    """Every (move, next state): the top block of a stack onto any other stack."""
    n = len(state)
    for s in range(n):
        src = state[s]
        if not src:
            continue
        block = src[-1]
        rest = src[:-1]
        for d in range(n):
            if d == s:
                continue
            new = list(state)
            new[s] = rest
            new[d] = state[d] + (block,)
            yield (block, s, d), tuple(new)


def _goal_state(goal: State, n_stacks: int) -> State:
    """The goal padded with empty stacks to the number of stacks in play."""
    return tuple(tuple(goal[s]) if s < len(goal) else () for s in range(n_stacks))


def astar(initial: State, goal: State, time_limit: float = 60.0, weight: float = 1.0,
          upper_bound: int | None = None, max_expansions: int | None = None) -> SearchResult:
    """(Weighted) A* from `initial` to `goal`; with weight 1 the first plan found is optimal.

    `upper_bound` prunes every node whose bound reaches it, so an exhausted open list proves that
    no plan shorter than the bound exists.
    """
    start_time = time.perf_counter()
    initial = tuple(tuple(s) for s in initial)
    n_blocks = sum(len(s) for s in initial)
    goal = _goal_state(goal, len(initial))
    h = Heuristic(goal, n_blocks)
    h0 = h(initial)
    g_best: dict[State, int] = {initial: 0}
    parent: dict[State, tuple[State, Move] | None] = {initial: None}
    counter = 0
    heap = [(h0 * weight, 0, counter, initial, h0)]
    expanded = 0
    proven_lb = h0
    deadline = start_time + time_limit
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        f, neg_g, _, state, hs = pop(heap)
        g = -neg_g
        if g > g_best.get(state, 1 << 30):
            continue
        if weight == 1.0 and f > proven_lb:
            proven_lb = int(f)
        if state == goal:
            moves = _path(parent, state)
            proven = weight == 1.0
            return SearchResult(moves, g, g if proven else max(h0, proven_lb), proven, expanded,
                                time.perf_counter() - start_time)
        expanded += 1
        if expanded & 127 == 0 and (time.perf_counter() > deadline or
                                     (max_expansions is not None and expanded >= max_expansions)):
            break
        g1 = g + 1
        get = g_best.get
        for move, child in successors(state):
            if g1 >= get(child, 1 << 30):
                continue
            hc = h(child)
            if upper_bound is not None and g1 + hc >= upper_bound:
                continue
            g_best[child] = g1
            parent[child] = (state, move)
            counter += 1
            push(heap, (g1 + weight * hc, -g1, counter, child, hc))
    seconds = time.perf_counter() - start_time
    if heap and weight == 1.0:
        # The least f still open is a bound too (an optimal path always keeps a node open).
        proven_lb = max(proven_lb, int(min(entry[0] for entry in heap)))
    if not heap and weight == 1.0 and upper_bound is not None:
        # Exhausted below the bound: nothing shorter than upper_bound exists.
        return SearchResult(None, None, upper_bound, True, expanded, seconds)
    return SearchResult(None, None, proven_lb if weight == 1.0 else h0, False, expanded, seconds)


def _path(parent: dict[State, tuple[State, Move] | None], state: State) -> list[Move]:
    """The moves from the root to `state`, following parent links."""
    moves: list[Move] = []
    link = parent[state]
    while link is not None:
        prev, move = link
        moves.append(move)
        link = parent[prev]
    moves.reverse()
    return moves


def lower_bound(initial: State, goal: State) -> int:
    """The heuristic value of the initial state: a cheap admissible bound on the plan length."""
    initial = tuple(tuple(s) for s in initial)
    return Heuristic(_goal_state(goal, len(initial)), sum(len(s) for s in initial))(initial)


def solve(initial: State, goal: State, time_limit: float = 60.0) -> SearchResult:
    """Best plan within `time_limit` seconds: a quick weighted plan first, then A* to prove it."""
    start = time.perf_counter()
    quick = astar(initial, goal, time_limit=max(0.05, time_limit * 0.2), weight=2.0)
    best_moves, best_cost = quick.moves, quick.cost
    lb = lower_bound(initial, goal)
    if best_cost is not None and best_cost == lb:
        return SearchResult(best_moves, best_cost, lb, True, quick.expanded, time.perf_counter() - start)
    remaining = max(0.05, time_limit - (time.perf_counter() - start))
    exact = astar(initial, goal, time_limit=remaining, upper_bound=best_cost)
    expanded = quick.expanded + exact.expanded
    seconds = time.perf_counter() - start
    if exact.moves is not None and exact.cost is not None:
        return SearchResult(exact.moves, exact.cost, exact.cost, True, expanded, seconds)
    if exact.proven and best_cost is not None:
        return SearchResult(best_moves, best_cost, best_cost, True, expanded, seconds)
    if best_moves is None:
        # No plan yet (tiny budget): a strongly weighted search always ends with some plan, quickly.
        fallback = astar(initial, goal, time_limit=float("inf"), weight=5.0)
        best_moves, best_cost = fallback.moves, fallback.cost
    assert best_cost is not None  # the quick search or the unlimited weighted one always ends with a plan
    bound = max(lb, exact.lower_bound)
    return SearchResult(best_moves, best_cost, bound, bound >= best_cost, expanded, seconds)
