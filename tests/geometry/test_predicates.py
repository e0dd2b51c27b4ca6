"""Exact geometry predicates agree with brute-force dense sampling on random cases."""

import math

import numpy as np
import shapely
from hypothesis import example, given, settings
from hypothesis import strategies as st

from csp.geometry import (
    VisibilityGraph,
    disk_in_workspace,
    first_contact,
    first_separation_violation,
    inflate_inner,
    inflate_outer,
    moving_disks_min_distance,
    path_length,
    position_at,
    segment_polygon_distance,
    swept_disk_hits_polygon,
    time_parameterise,
)

coord = st.floats(-5, 5, allow_nan=False, allow_infinity=False)
point = st.tuples(coord, coord)


def _convex(draw_points) -> shapely.Polygon:
    hull = shapely.MultiPoint(draw_points).convex_hull
    return hull if isinstance(hull, shapely.Polygon) and hull.area > 1e-3 else shapely.box(0, 0, 1, 1)


def _sampled_segment_distance(p, q, poly, n=4001) -> float:
    s = np.linspace(0, 1, n)
    pts = shapely.points(p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]))
    return float(shapely.distance(pts, poly).min())


@settings(max_examples=60, deadline=None)
@given(p=point, q=point, verts=st.lists(point, min_size=3, max_size=6), r=st.floats(0.05, 1.5))
def test_swept_disk_matches_dense_sampling(p, q, verts, r):
    poly = _convex(verts)
    exact = segment_polygon_distance(p, q, poly)
    sampled = _sampled_segment_distance(p, q, poly)
    step = math.dist(p, q) / 4000
    assert exact <= sampled + 1e-9
    assert sampled <= exact + step + 1e-9  # sampling can only overestimate, by at most half a step
    if abs(exact - r) > step:
        assert swept_disk_hits_polygon(p, q, r, poly) == (sampled < r)


@settings(max_examples=60, deadline=None)
@given(p=point, q=point, verts=st.lists(point, min_size=3, max_size=6), r=st.floats(0.05, 1.5))
@example(p=(4.5, -0.011240306587237495), q=(4.892837101130954, -3.2071987776207633),  # a grazing approach
         verts=[(0.0, 0.0), (2.7971821692785, -0.061147257281150225), (4.892837101130954, -3.2071987776207633)],
         r=0.9550491110670459)
def test_first_contact_is_the_first_sampled_violation(p, q, verts, r):
    poly = _convex(verts)
    s = first_contact(p, q, r, poly)
    grid = np.linspace(0, 1, 2001)
    d = shapely.distance(shapely.points(p[0] + grid * (q[0] - p[0]), p[1] + grid * (q[1] - p[1])), poly)
    inside = grid[d < r - 1e-6]
    if s is None:
        assert inside.size == 0
        return
    # No sample before the exact contact is in violation ...
    assert inside.size == 0 or s <= inside[0] + 1e-9
    # ... and the exact contact is a real touch (distance r), not an early false alarm. A grazing
    # approach may reach r - 1e-6 only long after s, so the sample that first crosses is no bound.
    at = shapely.distance(shapely.Point(p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])), poly)
    assert at <= r + 1e-6


@settings(max_examples=80, deadline=None)
@given(a0=point, a1=point, b0=point, b1=point, t0=st.floats(0, 5), dt=st.floats(0.01, 5))
def test_moving_disks_closed_form_matches_sampling(a0, a1, b0, b1, t0, dt):
    dist, t_at = moving_disks_min_distance(a0, a1, b0, b1, t0, t0 + dt)
    s = np.linspace(0, 1, 4001)
    ax, ay = a0[0] + s * (a1[0] - a0[0]), a0[1] + s * (a1[1] - a0[1])
    bx, by = b0[0] + s * (b1[0] - b0[0]), b0[1] + s * (b1[1] - b0[1])
    sampled = np.hypot(ax - bx, ay - by)
    assert dist <= sampled.min() + 1e-9
    rel_speed = math.hypot(a1[0] - b1[0] - a0[0] + b0[0], a1[1] - b1[1] - a0[1] + b0[1])
    assert sampled.min() <= dist + rel_speed / 4000 + 1e-9
    assert t0 - 1e-12 <= t_at <= t0 + dt + 1e-12


@settings(max_examples=40, deadline=None)
@given(verts=st.lists(point, min_size=3, max_size=6), r=st.floats(0.05, 1.5))
def test_outer_inflation_contains_minkowski_sum_and_inner_is_inside(verts, r):
    poly = _convex(verts)
    outer, inner = inflate_outer(poly, r), inflate_inner(poly, r)
    # A point on the boundary of the outer polygon is at least r away; inner boundary at most r.
    for ring, cmp in ((outer.exterior, "ge"), (inner.exterior, "le")):
        coords = np.asarray(ring.coords)
        d = shapely.distance(shapely.points(coords), poly)
        assert (d >= r - 1e-9).all() if cmp == "ge" else (d <= r + 1e-6).all()
    mids = np.asarray(outer.exterior.coords)
    mids = (mids[1:] + mids[:-1]) / 2
    assert (shapely.distance(shapely.points(mids), poly) >= r - 1e-9).all()
    # Dense points along the outer ring (chords included) all keep the radius.
    ring = outer.exterior
    dense = [ring.interpolate(f, normalized=True) for f in np.linspace(0, 1, 2001)]
    assert (shapely.distance(dense, poly) >= r - 1e-9).all()


@settings(max_examples=40, deadline=None)
@given(p=point, q=point, r=st.floats(0.05, 1.0))
def test_workspace_containment_matches_sampling(p, q, r):
    ws = (-4, -4, 4, 4)
    s = np.linspace(0, 1, 501)
    xs, ys = p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])
    sampled = bool(((xs - r >= -4) & (xs + r <= 4) & (ys - r >= -4) & (ys + r <= 4)).all())
    assert disk_in_workspace(p, q, r, ws) == sampled


@settings(max_examples=60, deadline=None)
@given(a=st.lists(point, min_size=1, max_size=4), b=st.lists(point, min_size=1, max_size=4),
       limit=st.floats(0.1, 3.0))
def test_pairwise_separation_matches_sampling(a, b, limit):
    ta = [(x, y, float(k)) for k, (x, y) in enumerate(a)]
    tb = [(x, y, 0.7 * k) for k, (x, y) in enumerate(b)]
    hit = first_separation_violation(ta, tb, limit, tol=0.0)
    end = max(ta[-1][2], tb[-1][2]) + 1
    times = np.linspace(0, end, 6001)
    d = np.array([math.dist(position_at(ta, t), position_at(tb, t)) for t in times])
    if hit is None:
        assert d.min() >= limit - 1e-9
    else:
        t_hit, _dist = hit
        assert math.dist(position_at(ta, t_hit), position_at(tb, t_hit)) <= limit + 1e-6
        below = times[d < limit - 1e-6]
        if below.size:
            assert t_hit <= below[0] + 1e-9


def test_time_parameterisation_keeps_the_speed_limit():
    traj = time_parameterise([(0, 0), (3, 4), (3, 4), (3, 8)], 2.0)
    assert traj == [(0.0, 0.0, 0.0), (3.0, 4.0, 2.5), (3.0, 8.0, 4.5)]
    assert path_length([(0, 0), (3, 4), (3, 8)]) == 9.0


def test_visibility_path_is_shortest_and_safe_around_a_box():
    box = [(4, 4), (6, 4), (6, 6), (4, 6)]
    vg = VisibilityGraph([box], 0.5, (0, 0, 10, 10))
    length, path = vg.shortest_path_to_rect((1, 5), (9, 4.9, 9.5, 5.1))
    for a, b in zip(path, path[1:], strict=False):
        assert segment_polygon_distance(a, b, box) >= 0.5 - 1e-9
    lb = VisibilityGraph([box], 0.5, (0, 0, 10, 10), outer=False).lower_bound_to_rect((1, 5), (9, 4.9, 9.5, 5.1))
    # The true shortest length lies between the two; the bound ignores visibility on the last stretch.
    assert lb <= length <= lb * 1.03
    assert lb > 8.0  # the straight line is blocked
