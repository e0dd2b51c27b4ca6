"""The exact tangent graph: an analytic case, drawn polylines outside the obstacles, agreement with
the polygonal visibility graphs it replaces, and the bound graph never above the plan graph."""

import math

import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.geometry import VisibilityGraph
from csp.geometry.tangent import TangentGraph, polyline

SQUARE = [[4.0, -1.0], [6.0, -1.0], [6.0, 1.0], [4.0, 1.0]]
REGION = (-20.0, -20.0, 20.0, 20.0)


def _length(points) -> float:
    return sum(math.dist(a, b) for a, b in zip(points, points[1:], strict=False))


def test_path_around_a_square_has_the_analytic_length():
    m = 0.3
    graph = TangentGraph([SQUARE], m, REGION)
    path = graph.shortest_path((0.0, 0.0), (10.0, 0.0, 10.0, 0.0))
    # Start -> tangent to the corner circle at (4, 1) -> arc to the top -> along y = 1 + m -> mirror.
    d = math.hypot(4.0, 1.0)
    base, gamma = math.atan2(-1.0, -4.0), math.acos(m / d)
    theta = next(t % (2 * math.pi) for t in (base + gamma, base - gamma) if math.pi / 2 < t % (2 * math.pi) < math.pi)
    expected = 2 * (math.sqrt(d * d - m * m) + m * (theta - math.pi / 2)) + 2.0
    assert abs(path.length - expected) < 1e-9
    assert sum(p.circle >= 0 for p in path.pieces) == 2


def test_drawn_polyline_stays_outside_and_within_the_tolerance():
    m = 0.3
    graph = TangentGraph([SQUARE], m, REGION)
    path = graph.shortest_path((0.0, 0.4), (10.0, -0.5, 10.5, 0.5))
    pts = polyline(path, m, rel_tol=2e-7)
    square = shapely.Polygon(SQUARE)
    assert min(square.distance(shapely.LineString([a, b])) for a, b in zip(pts, pts[1:], strict=False)) >= m - 1e-12
    assert path.length <= _length(pts) <= path.length * (1 + 2e-7) + 1e-12


convex = st.builds(
    lambda cx, cy, s, k, a: [[round(cx + s * math.cos(a + 2 * math.pi * i / k), 3),
                              round(cy + s * math.sin(a + 2 * math.pi * i / k), 3)] for i in range(k)],
    st.floats(3, 17), st.floats(2, 8), st.floats(0.5, 1.5), st.integers(3, 6), st.floats(0, math.pi))


@settings(max_examples=25, deadline=None)
@given(st.lists(convex, min_size=1, max_size=4), st.floats(1, 9), st.floats(1, 9))
def test_exact_length_lies_between_the_polygonal_bound_and_the_polygonal_plan(polys, y0, y1):
    m, region = 0.3, (0.3, 0.3, 19.7, 9.7)
    start, rect = (1.0, y0), (18.5, y1 - 0.5, 19.5, y1 + 0.5)
    blocked = shapely.unary_union([shapely.Polygon(p).buffer(m) for p in polys])
    if blocked.covers(shapely.Point(start)):
        return
    exact = TangentGraph(polys, m, region).shortest_path(start, rect)
    outer = VisibilityGraph(polys, m, (0, 0, 20, 10), outer=True).shortest_path_to_rect(start, rect)
    inner = VisibilityGraph(polys, m, (0, 0, 20, 10), outer=False).lower_bound_to_rect(start, rect)
    relaxed = TangentGraph(polys, m - 1e-6, region, check_arcs=False).shortest_path(start, rect)
    if outer is not None:
        assert exact is not None and exact.length <= outer[0] + 1e-9
    if exact is not None:
        assert inner <= exact.length + 1e-9
        assert relaxed is not None and relaxed.length <= exact.length + 1e-9
        drawn = polyline(exact, m)
        lines = [shapely.LineString([a, b]) for a, b in zip(drawn, drawn[1:], strict=False) if a != b]
        assert all(shapely.Polygon(p).distance(line) >= m - 1e-9 for p in polys for line in lines)
