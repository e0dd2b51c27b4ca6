"""Shape Formation's phase grids and a fast planner: per shape the cheapest legal phase by Hungarian
assignment, then a nearest-ready tour improved by 2-opt (the exact planner's hint and fallback)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from csp.tasks.shape_formation.outline import Outline

Point2 = tuple[float, float]

CONFLICT_PENALTY = 0.05  # metres of assignment cost charged per slot that covers a box's start


@dataclass(frozen=True)
class Scene:
    """The geometry the planner needs, independent of the pydantic instance model."""

    table: tuple[float, float, float, float]
    size: float
    boxes: dict[str, tuple[str, Point2]]  # name -> (colour, start)
    bowls: list[tuple[Point2, float]]
    outlines: list[tuple[str, Outline]]  # (colour, outline) in the instance's shape order
    home: Point2
    v_max: float
    handle: float


def on_table(scene: Scene, p: Point2, margin: float = 0.0) -> bool:
    xmin, ymin, xmax, ymax = scene.table
    h = scene.size / 2 + margin
    eps = 1e-9
    return xmin + h - eps <= p[0] <= xmax - h + eps and ymin + h - eps <= p[1] <= ymax - h + eps


def square_disk_distance(p: Point2, size: float, center: Point2) -> float:
    """Distance from an axis-aligned square footprint centred at p to a point (0 inside)."""
    dx = max(abs(center[0] - p[0]) - size / 2, 0.0)
    dy = max(abs(center[1] - p[1]) - size / 2, 0.0)
    return math.hypot(dx, dy)


def touches_bowl(scene: Scene, p: Point2, margin: float = 0.0) -> int | None:
    """Index of the first bowl the footprint at p touches (distance <= radius), else None."""
    for k, (c, r) in enumerate(scene.bowls):
        if square_disk_distance(p, scene.size, c) <= r + margin + 1e-9:
            return k
    return None


def overlaps(p: Point2, q: Point2, size: float, margin: float = 0.0) -> bool:
    """Two equal axis-aligned squares overlap when their interiors meet (touching edges is allowed)."""
    lim = size + margin - 1e-9
    return abs(p[0] - q[0]) < lim and abs(p[1] - q[1]) < lim


def grid_points(outline: Outline, n: int, phases: int) -> np.ndarray:
    """The phase grid, array (phases, n, 2): on a closed outline phase j's first point sits at arc
    parameter (j + 1/2) / phases of the even gap and the others follow one even gap apart; a line
    has one phase, its n points spread from end to end (one point: the middle)."""
    if not outline.closed:
        ks = np.array([0.5]) if n == 1 else np.arange(n) / (n - 1)
        return outline.points_at(outline.length * ks)[None]
    gap = outline.even_gap(n)
    params = (np.arange(phases)[:, None] + 0.5) * (gap / phases) + np.arange(n)[None, :] * gap
    return outline.points_at(params)


def phase_grids(scene: Scene, outline: Outline, n: int, phases: int) -> dict[int, list[Point2]]:
    """The phases whose n points all satisfy the static rules exactly (footprint on the table, not
    touching a bowl, no two overlapping), each with its points; the only phases a valid plan can use."""
    found: dict[int, list[Point2]] = {}
    for j, pts in enumerate(grid_points(outline, n, phases)):
        points = [(float(px), float(py)) for px, py in pts]
        if not all(on_table(scene, q) and touches_bowl(scene, q) is None for q in points):
            continue
        if any(overlaps(points[u], points[v], scene.size) for u in range(n) for v in range(u + 1, n)):
            continue
        found[j] = points
    return found


def _assign(starts: list[Point2], slots: list[Point2]) -> tuple[list[int], float]:
    """Optimal box-to-slot assignment by loaded distance: column index per box, total distance."""
    cost = np.array([[math.dist(b, s) for s in slots] for b in starts])
    rows, cols = linear_sum_assignment(cost)
    order = [0] * len(starts)
    for r, c in zip(rows, cols, strict=True):
        order[r] = int(c)
    return order, float(cost[rows, cols].sum())


def choose_slots(scene: Scene, phases: int) -> dict[str, Point2] | None:
    """Each box's point: per shape, the legal phase of least assignment cost (points that cover some
    box's start are penalised, as they force an order); None when some shape has no legal phase."""
    placement: dict[str, Point2] = {}
    others = np.array([start for _c, start in scene.boxes.values()], dtype=float).reshape(-1, 2)
    for colour, outline in scene.outlines:
        names = [n for n, (c, _p) in scene.boxes.items() if c == colour]
        starts = [scene.boxes[n][1] for n in names]
        best: tuple[float, list[Point2], list[int]] | None = None
        for slots in phase_grids(scene, outline, len(names), phases).values():
            g = np.asarray(slots)
            cols, dist = _assign(starts, slots)
            conflicts = int((np.abs(g[:, None, :] - others[None, :, :]) < scene.size - 1e-9).all(-1).sum())
            score = dist + CONFLICT_PENALTY * conflicts
            if best is None or score < best[0] - 1e-12:
                best = (score, slots, cols)
        if best is None:
            return None
        _score, slots, cols = best
        for name, col in zip(names, cols, strict=True):
            placement[name] = slots[col]
    chosen = list(placement.values())
    if any(overlaps(chosen[i], chosen[j], scene.size)
           for i in range(len(chosen)) for j in range(i + 1, len(chosen))):
        return None
    return placement


def precedence(scene: Scene, placement: dict[str, Point2]) -> dict[str, set[str]]:
    """For each box, the boxes that must be moved before it (their start lies under its slot)."""
    return {a: {b for b, (_c, start) in scene.boxes.items() if b != a and overlaps(slot, start, scene.size)}
            for a, slot in placement.items()}


def _improve(seq: list[int], m: list[list[float]], ok) -> list[int]:
    """Local search on a path seq (fixed first and last nodes) over cost matrix m: first-improving
    2-opt reversals and single-node relocations, with O(1) deltas; `ok` vets a candidate."""
    improved = True
    while improved:
        improved = False
        n = len(seq)
        fwd = [0.0]
        rev = [0.0]
        for k in range(n - 1):
            fwd.append(fwd[-1] + m[seq[k]][seq[k + 1]])
            rev.append(rev[-1] + m[seq[k + 1]][seq[k]])
        for i in range(1, n - 1):
            for j in range(i + 1, n - 1):
                a, b, c, d = seq[i - 1], seq[i], seq[j], seq[j + 1]
                delta = m[a][c] + m[b][d] - m[a][b] - m[c][d] + (rev[j] - rev[i]) - (fwd[j] - fwd[i])
                if delta < -1e-9:
                    cand = seq[:i] + seq[i:j + 1][::-1] + seq[j + 1:]
                    if ok(cand):
                        seq, improved = cand, True
                        break
            if improved:
                break
            for j in range(0, n - 1):
                if j in (i - 1, i):
                    continue
                p, x, q = seq[i - 1], seq[i], seq[i + 1]
                u, w = seq[j], seq[j + 1]
                delta = m[p][q] - m[p][x] - m[x][q] + m[u][x] + m[x][w] - m[u][w]
                if delta < -1e-9:
                    rest = seq[:i] + seq[i + 1:]
                    at = j + 1 if j < i else j
                    cand = rest[:at] + [x] + rest[at:]
                    if ok(cand):
                        seq, improved = cand, True
                        break
            if improved:
                break
    return seq


def order_moves(scene: Scene, placement: dict[str, Point2]) -> list[str] | None:
    """Move order: nearest ready box first, then 2-opt and single-box relocation while they shorten
    the empty travel and keep the precedences; None when the precedences are cyclic."""
    names = list(placement)
    n = len(names)
    before_names = precedence(scene, placement)
    before = [{names.index(b) for b in before_names[a]} for a in names]
    starts = [scene.boxes[a][1] for a in names]
    # Nodes 0..n-1 are boxes (leaving from its slot, arriving at its start); n is home, n + 1 the end.
    m = [[math.dist(placement[a], s) for s in starts] + [0.0, 0.0] for a in names]
    m.append([math.dist(scene.home, s) for s in starts] + [0.0, 0.0])
    m.append([0.0] * (n + 2))

    def respects(seq: list[int]) -> bool:
        done: set[int] = set()
        for k in seq[1:-1]:
            if not before[k] <= done:
                return False
            done.add(k)
        return True

    order: list[int] = []
    left = set(range(n))
    last = n
    while left:
        ready = [k for k in sorted(left) if before[k] <= set(order)]
        if not ready:
            return None
        last = min((m[last][k], k) for k in ready)[1]
        order.append(last)
        left.remove(last)
    seq = _improve([n, *order, n + 1], m, respects)
    return [names[k] for k in seq[1:-1]]


def reference(scene: Scene, phases: int) -> tuple[list[str], dict[str, Point2]] | None:
    """A fast plan (move order and points), or None when this planner finds none."""
    placement = choose_slots(scene, phases)
    if placement is None:
        return None
    order = order_moves(scene, placement)
    if order is None:
        return None
    return order, placement


def lower_bound(scene: Scene, tolerance: float) -> float:
    """A lower bound on the time of every valid plan (see the task module docstring for the proof)."""
    outlines = dict(scene.outlines)
    must = [n for n, (c, p) in scene.boxes.items() if outlines[c].distance(p) > tolerance]
    if not must:
        return 0.0
    loaded = sum(max(outlines[c].distance(p) - tolerance, 0.0) for n, (c, p) in scene.boxes.items() if n in must)
    first = min(math.dist(scene.home, p) for _c, p in scene.boxes.values())
    legs = min(max(min(o.distance(p) for _c, o in scene.outlines) - tolerance, 0.0) for _c, p in scene.boxes.values())
    return 2 * scene.handle * len(must) + (loaded + first + legs * (len(must) - 1)) / scene.v_max
