"""Exact Shape Formation plans: A* over (boxes moved, grid points filled, gripper's point), the phase of
each shape fixed by its first box.

The search space is the task's rules on canonical places (every box ends on one point of its
shape's phase grid, all boxes of a shape on one phase, a point covering a waiting box's start is
filled only once that box has left), so its optimum is the optimum of every valid plan. The
heuristic is admissible, the sum of two matchings: every waiting box is carried to its own free
point of its shape (optimal assignment), and every waiting box is reached from its own source, the
gripper's point for the next box and a point still to be filled for the others (optimal assignment). The search stops after a fixed number of expansions (the same
on every machine); the least f-value left open is then a lower bound on every valid plan.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from csp.tasks.shape_formation.plan import Point2, Scene, overlaps, phase_grids

EXPANSIONS = 200_000  # states expanded before the search stops with its bound, up to EXACT_BOXES boxes
EXACT_BOXES = 10  # the largest instances searched to the end (tiers 1-3)
LARGE_EXPANSIONS = 30  # expansions on larger instances: the bound only, at a few seconds each

Key = tuple[int, int, int]  # a state: (boxes moved, points filled) as bit sets, the gripper's point (-1: home)
Phase = tuple[int, ...]  # per shape its phase, -1 while no box is on it
Entry = tuple[float, int, float, int, int, int, Phase]  # on the heap: (f, evaluated, g, moved, used, last, phase)


@dataclass(frozen=True)
class ExactResult:
    """The best plan found, a lower bound on every valid plan's total time and whether it is optimal."""

    order: list[str]
    placement: dict[str, Point2]
    lower_bound: float
    optimal: bool
    status: str


def expansions_for(n: int) -> int:
    """The search's expansion limit for n boxes."""
    return EXPANSIONS if n <= EXACT_BOXES else LARGE_EXPANSIONS


def solve_exact(scene: Scene, phases: int, incumbent: tuple[list[str], dict[str, Point2]] | None = None,
                expansions: int | None = None) -> ExactResult | None:
    """The optimal plan, or after `expansions` (default `expansions_for`) the incumbent with the
    search's bound; None when some shape has no legal phase."""
    tables = _Tables.of(scene, phases)
    if tables is None:
        return None
    n = tables.n
    if expansions is None:
        expansions = expansions_for(n)
    bound_cap = math.inf
    if incumbent is not None:
        bound_cap = _travel(scene, *incumbent)
    found = _search(tables, expansions, bound_cap)
    if found.goal is not None:
        order, placement = [], {}
        key = found.goal
        while key in found.parent:
            key, b, q = found.parent[key]
            order.append(tables.names[b])
            placement[tables.names[b]] = tables.points[q]
        order.reverse()
        return ExactResult(order=order, placement=placement, lower_bound=_time(scene, found.goal_g, n), optimal=True,
                           status=f"optimal after {found.expanded} expansions")
    # Stopped (or every state pruned by the incumbent, which is then optimal): the least open f bounds every plan.
    open_bound = min((entry[0] for entry in found.heap), default=bound_cap)
    if incumbent is None:
        return None
    travel = bound_cap
    bound = min(open_bound, travel)
    return ExactResult(order=list(incumbent[0]), placement=dict(incumbent[1]), lower_bound=_time(scene, bound, n),
                       optimal=bound >= travel - 1e-9, status=f"stopped after {found.expanded} expansions")


@dataclass
class _Tables:
    """The search's fixed data: boxes and grid points by index, their distances, which points cover which
    starts, and the heuristic's parts (the per-shape loaded-leg matchings cached as they are computed)."""

    names: list[str]
    n: int
    shape_of: list[int]  # box -> shape index
    grids: list[dict[int, list[Point2]]]  # shape -> phase -> its legal points
    points: list[Point2]
    point_phase: list[int]
    by_phase: dict[tuple[int, int], list[int]]  # (shape, phase) -> point indices
    allowed: list[list[int]]  # shape -> the points of all its legal phases
    load: list[list[float]]  # box -> point: loaded leg
    empty: list[list[float]]  # point -> box: empty leg
    home: list[float]  # home -> box
    cover: list[int]  # point -> the boxes whose start it covers (bit set)
    load_np: np.ndarray
    empty_np: np.ndarray
    home_np: np.ndarray
    box_mask: list[int]  # shape -> its boxes (bit set)
    point_mask: list[int]  # shape -> its points (bit set)
    carried: dict[tuple[int, int, int, int], float]  # a shape's loaded-leg matching depends on it alone

    @classmethod
    def of(cls, scene: Scene, phases: int) -> _Tables | None:
        """The tables of a scene, or None when some shape has no legal phase."""
        names = list(scene.boxes)
        n = len(names)
        colours = [c for c, _o in scene.outlines]
        shape_of = [colours.index(scene.boxes[a][0]) for a in names]
        start = [scene.boxes[a][1] for a in names]
        counts = [shape_of.count(i) for i in range(len(colours))]
        grids = [phase_grids(scene, o, counts[i], phases) for i, (_c, o) in enumerate(scene.outlines)]
        if any(not g for g in grids):
            return None
        points: list[Point2] = []
        point_shape: list[int] = []
        point_phase: list[int] = []
        by_phase: dict[tuple[int, int], list[int]] = {}
        for i, grid in enumerate(grids):
            for j, phase_points in grid.items():
                for p in phase_points:
                    by_phase.setdefault((i, j), []).append(len(points))
                    points.append(p)
                    point_shape.append(i)
                    point_phase.append(j)
        load = [[math.dist(start[b], points[q]) for q in range(len(points))] for b in range(n)]
        empty = [[math.dist(points[q], start[b]) for b in range(n)] for q in range(len(points))]
        home = [math.dist(scene.home, start[b]) for b in range(n)]
        cover = [sum(1 << c for c in range(n) if overlaps(points[q], start[c], scene.size)) for q in range(len(points))]
        allowed = [[q for j in grids[i] for q in by_phase[i, j]] for i in range(len(grids))]
        return cls(
            names=names, n=n, shape_of=shape_of, grids=grids, points=points, point_phase=point_phase,
            by_phase=by_phase, allowed=allowed, load=load, empty=empty, home=home, cover=cover,
            load_np=np.array(load), empty_np=np.array(empty), home_np=np.array(home),
            box_mask=[sum(1 << b for b in range(n) if shape_of[b] == i) for i in range(len(grids))],
            point_mask=[sum(1 << q for q in range(len(points)) if point_shape[q] == i) for i in range(len(grids))],
            carried={})

    def free_points(self, i: int, used: int, phase: Phase) -> list[int]:
        """Shape i's points not yet filled, on its phase (or on every legal phase while it has none)."""
        pts = self.by_phase[i, phase[i]] if phase[i] >= 0 else self.allowed[i]
        return [q for q in pts if not used >> q & 1]

    def carry(self, moved: int, used: int, phase: Phase) -> float:
        """The loaded legs still to come: per shape, waiting boxes matched to free points."""
        n, shape_of, box_mask, point_mask, carried = self.n, self.shape_of, self.box_mask, self.point_mask, self.carried
        total = 0.0
        for i in range(len(self.grids)):
            key = (i, moved & box_mask[i], used & point_mask[i], phase[i])
            part = carried.get(key)
            if part is None:
                rows = [b for b in range(n) if shape_of[b] == i and not moved >> b & 1]
                part = 0.0
                if rows:
                    sub = self.load_np.take(rows, 0).take(self.free_points(i, used, phase), 1)
                    r, c = linear_sum_assignment(sub)
                    part = float(sub[r, c].sum())
                carried[key] = part
            total += part
        return total

    def h(self, moved: int, used: int, phase: Phase, last: int) -> float:
        # Two matchings bound what is left: each waiting box is carried to its own free point of its
        # shape, and is reached from its own source (the gripper's point, or a point still to be filled).
        waiting = [b for b in range(self.n) if not moved >> b & 1]
        if not waiting:
            return 0.0
        total = self.carry(moved, used, phase)
        sources: list[int] = [] if last < 0 else [last]
        for i in range(len(self.grids)):
            sources += self.free_points(i, used, phase)
        empty_np = self.empty_np
        reach = empty_np.take(sources, 0).take(waiting, 1).T if last >= 0 else \
            np.hstack([self.home_np.take(waiting)[:, None], empty_np.take(sources, 0).take(waiting, 1).T])
        r, c = linear_sum_assignment(reach)
        return float(total + reach[r, c].sum())


@dataclass
class _Found:
    """Where the search ended: the goal reached (None if it stopped) with its travel, the expansions made,
    the entries left open and every state's parent (state, box, point)."""

    goal: Key | None
    goal_g: float
    expanded: int
    heap: list[Entry]
    parent: dict[Key, tuple[Key, int, int]]


def _search(t: _Tables, expansions: int, bound_cap: float) -> _Found:
    """A* from nothing moved, pruning what cannot beat `bound_cap`, for at most `expansions` expansions."""
    no_phase = tuple(-1 for _ in t.grids)
    best_g: dict[Key, float] = {(0, 0, -1): 0.0}
    parent: dict[Key, tuple[Key, int, int]] = {}
    # Entries (f, evaluated, g, moved, used, last, phase): children enter with the larger of their
    # parent's f (the parent's heuristic bounds every completion through them) and their g plus the
    # loaded legs still to come (cached per shape), and get the full heuristic only at the top.
    heap: list[Entry] = [(t.h(0, 0, no_phase, -1), 1, 0.0, 0, 0, -1, no_phase)]
    full = (1 << t.n) - 1
    expanded = 0
    while heap:
        f, evaluated, g, moved, used, last, phase = heapq.heappop(heap)
        key = (moved, used, last)
        if g > best_g.get(key, math.inf) + 1e-12:
            continue
        if not evaluated:
            f = max(f, g + t.h(moved, used, phase, last))
            if f > bound_cap + 1e-9:
                continue  # cannot beat the incumbent
            heapq.heappush(heap, (f, 1, g, moved, used, last, phase))
            continue
        if moved == full:
            return _Found(goal=key, goal_g=g, expanded=expanded, heap=heap, parent=parent)
        if expanded >= expansions:
            heapq.heappush(heap, (f, 1, g, moved, used, last, phase))
            break
        expanded += 1
        _expand(t, (f, evaluated, g, moved, used, last, phase), bound_cap, best_g, parent, heap)
    return _Found(goal=None, goal_g=math.inf, expanded=expanded, heap=heap, parent=parent)


def _expand(t: _Tables, entry: Entry, bound_cap: float, best_g: dict[Key, float],
            parent: dict[Key, tuple[Key, int, int]], heap: list[Entry]) -> None:
    """Push every child of `entry`: a waiting box carried to a free point of its shape's phase, once the
    boxes whose starts that point covers have left."""
    f, _evaluated, g, moved, used, last, phase = entry
    key = (moved, used, last)
    load, empty, home, cover = t.load, t.empty, t.home, t.cover
    for b in range(t.n):
        if moved >> b & 1:
            continue
        i = t.shape_of[b]
        into = home[b] if last < 0 else empty[last][b]
        pts = t.by_phase[i, phase[i]] if phase[i] >= 0 else t.allowed[i]
        for q in pts:
            if used >> q & 1 or cover[q] & ~moved & ~(1 << b):
                continue
            g2 = g + into + load[b][q]
            k2 = (moved | 1 << b, used | 1 << q, q)
            if g2 < best_g.get(k2, math.inf) - 1e-12:
                ph2 = phase if phase[i] >= 0 else tuple(t.point_phase[q] if s == i else p for s, p in enumerate(phase))
                f2 = max(f, g2 + t.carry(k2[0], k2[1], ph2))
                if f2 > bound_cap + 1e-9:
                    continue  # cannot beat the incumbent
                best_g[k2] = g2
                parent[k2] = (key, b, q)
                heapq.heappush(heap, (f2, 0, g2, k2[0], k2[1], q, ph2))


def _time(scene: Scene, travel: float, n: int) -> float:
    return travel / scene.v_max + 2 * scene.handle * n


def _travel(scene: Scene, order: list[str], placement: dict[str, Point2]) -> float:
    pos, total = scene.home, 0.0
    for a in order:
        s = scene.boxes[a][1]
        total += math.dist(pos, s) + math.dist(s, placement[a])
        pos = placement[a]
    return total
