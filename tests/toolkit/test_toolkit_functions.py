"""csp_toolkit on small cases whose answers are known by hand."""

import math

import pytest

from csp_toolkit import assignment, cpsat, geometry, sampling, search
from csp_toolkit.api import api_lines

WALL = [(1, 0), (1, 1), (1, 2)]  # cells (row, col) blocked on a 4 x 4 grid: a wall with a gap at col 3


def grid_succ(cell):
    return [(n, 1.0) for n in search.grid_neighbours(cell, 4, 4, WALL)]


def manhattan(cell):
    return abs(cell[0] - 3) + abs(cell[1] - 0)


@pytest.mark.parametrize("algo", [search.astar, search.ida_star])
def test_astar_and_ida_on_a_grid_go_round_the_wall(algo):
    result = algo((0, 0), grid_succ, lambda c: c == (3, 0), manhattan)
    # Around the wall through its only gap at column 3: 3 right, 3 down, 3 left.
    assert result.found and result.cost == 9
    assert result.path[0] == (0, 0) and result.path[-1] == (3, 0) and (1, 3) in result.path
    assert all(abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 for a, b in zip(result.path, result.path[1:], strict=False))


def test_bfs_and_uniform_cost_agree_with_astar_and_astar_expands_fewer():
    bfs = search.bfs((0, 0), lambda c: search.grid_neighbours(c, 4, 4, WALL), lambda c: c == (3, 0))
    ucs = search.uniform_cost((0, 0), grid_succ, lambda c: c == (3, 0))
    star = search.astar((0, 0), grid_succ, lambda c: c == (3, 0), manhattan)
    assert bfs.cost == ucs.cost == star.cost == 9
    # On an open 20 x 20 grid the heuristic leads A* straight along the row; Dijkstra floods a diamond.
    def open_succ(c):
        return [(n, 1.0) for n in search.grid_neighbours(c, 20, 20)]

    far = search.astar((0, 0), open_succ, lambda c: c == (0, 15), lambda c: abs(c[0]) + abs(c[1] - 15))
    flood = search.uniform_cost((0, 0), open_succ, lambda c: c == (0, 15))
    assert far.cost == flood.cost == 15 and far.expanded < flood.expanded / 4


def test_uniform_cost_prefers_cheap_detour():
    edges = {"s": [("a", 1.0), ("g", 5.0)], "a": [("b", 1.0)], "b": [("g", 1.0)], "g": []}
    result = search.uniform_cost("s", lambda s: edges[s], lambda s: s == "g")
    assert result.path == ["s", "a", "b", "g"] and result.cost == 3


@pytest.mark.parametrize("algo", [search.astar, search.ida_star])
def test_node_limit_stops_the_search(algo):
    result = algo(0, lambda n: [(n + 1, 1.0)], lambda n: n == 10_000, max_nodes=50)
    assert not result.found and result.limit_hit and result.expanded <= 50


def test_unreachable_goal_is_not_found_without_hitting_the_limit():
    result = search.bfs((0, 0), lambda c: search.grid_neighbours(c, 2, 2), lambda c: c == (5, 5))
    assert not result.found and not result.limit_hit


def test_cpsat_assignment_finds_the_least_cost_and_respects_forbidden_pairs():
    costs = [[4, 1, 3], [2, 0, 5], [3, 2, 2]]
    result = cpsat.assign(costs)
    assert result.status == "optimal" and result.cost == 5 and result.agent_of == [1, 0, 2]
    forbidden = cpsat.assign([[4, None, 3], [2, 0, 5], [3, 2, 2]])
    assert forbidden.agent_of[1] != 0
    # Agent 0 may take two tasks: tasks 0 and 1 are cheapest there (1 + 1), task 2 at agent 1.
    shared = cpsat.assign([[1, 1, 9], [9, 9, 1]], capacity=[2, 1])
    assert shared.agent_of == [0, 0, 1] and shared.cost == 3


def test_hungarian_matches_cpsat_on_a_square_matrix():
    costs = [[4, 1, 3], [2, 0, 5], [3, 2, 2]]
    pairs, total = assignment.hungarian(costs)
    assert total == cpsat.assign(costs).cost == 5 and sorted(pairs) == [(0, 1), (1, 0), (2, 2)]
    assert assignment.hungarian([[1, 2, 3], [3, 1, 2]], maximize=True)[1] == 6


def test_cpsat_schedule_and_packing():
    plan = cpsat.schedule([3, 2, 2], precedences=[(0, 2)])
    assert plan.makespan == 7 and plan.starts[2] >= plan.starts[0] + 3
    parallel = cpsat.schedule([3, 2, 2], demands=[1, 1, 1], capacity=2)
    assert parallel.makespan == 4
    packed = cpsat.bin_packing([5, 4, 3, 3, 2], 8)
    assert packed.bins == 3
    for b in set(packed.bin_of):
        assert sum(s for s, k in zip([5, 4, 3, 3, 2], packed.bin_of, strict=True) if k == b) <= 8


def test_tangent_graph_shortest_path_matches_hand_computed_length():
    square = geometry.polygon([(1, -1), (3, -1), (3, 1), (1, 1)])
    path, length = geometry.shortest_path([square], (0, 0), (4, 0))
    # Over (or under) the square's corners: sqrt(2) + 2 + sqrt(2).
    assert length == pytest.approx(2 + 2 * math.sqrt(2))
    assert path[0] == (0, 0) and path[-1] == (4, 0) and len(path) == 4
    # From (0, -3) the near corner (1, -1) is visible but not tangent: the reduced graph drops that edge
    # and keeps the shortest path, (0, -3) -> (1, 1) -> (4, 3) (or its mirror image through (3, -1)).
    ends = [(0, -3), (4, 3)]
    full, tangent = geometry.visibility_graph([square], ends), geometry.tangent_graph([square], ends)
    assert full.has_edge((0, -3), (1, -1)) and not tangent.has_edge((0, -3), (1, -1))
    hand = math.hypot(1, 4) + math.hypot(3, 2)
    assert geometry.graph_shortest_path(tangent, *ends)[1] == pytest.approx(hand)
    assert geometry.graph_shortest_path(full, *ends)[1] == pytest.approx(hand)


def test_inflate_contains_every_point_within_the_radius():
    square = geometry.polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
    grown = geometry.inflate(square, 0.5)
    for k in range(64):
        a = 2 * math.pi * k / 64
        # Points at exactly the radius from the corner (1, 1) must be covered by the outer approximation.
        assert grown.covers(geometry.Point(1 + 0.5 * math.cos(a) * 0.999, 1 + 0.5 * math.sin(a) * 0.999))


def test_time_parameterisation_and_conflicts():
    a = geometry.time_parameterise([(0, 0), (4, 0)], v_max=2)
    assert a == [(0.0, 0.0, 0.0), (4.0, 0.0, 2.0)]
    b = geometry.time_parameterise([(4, 0), (0, 0)], v_max=2)
    hit = geometry.conflicts({"a": a, "b": b}, 0.5)
    assert len(hit) == 1 and hit[0].time == pytest.approx(1.0) and hit[0].distance == pytest.approx(0.0)
    # The same crossing with b waiting 3 s at its start: b leaves after a has passed; they still meet head on.
    late = geometry.time_parameterise([(4, 1), (0, 1)], v_max=2, waits={0: 3.0})
    assert geometry.conflicts({"a": a, "b": late}, 0.5) == []
    assert geometry.closest_approach(a, late)[0] == pytest.approx(1.0)


def test_ompl_plan_avoids_the_obstacle():
    square = geometry.polygon([(1, -1), (3, -1), (3, 1), (1, 1)])
    path = sampling.plan((0, 0), (4, 0), [square], (-1, -3, 5, 3), radius=0.1, time_limit_s=0.5)
    assert path is not None and path[0] == (0, 0) and path[-1] == (4, 0)
    assert geometry.path_clear(path, [square], radius=0.1)
    assert geometry.path_length(path) >= 2 + 2 * math.sqrt(1.1 ** 2 + 1) - 1e-6


def test_api_lists_every_public_function_with_its_docstring():
    lines = api_lines()
    for name in ("search.astar", "cpsat.assign", "assignment.hungarian", "geometry.tangent_graph",
                 "geometry.conflicts", "sampling.plan"):
        assert any(line.startswith(name + "(") for line in lines)
    assert all("): " in line and not line.endswith(": ") for line in lines)


def test_the_toolkit_imports_nothing_of_the_benchmark():
    import ast
    from pathlib import Path

    import csp_toolkit

    for path in Path(csp_toolkit.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            assert not any(n == "csp" or n.startswith("csp.") for n in names), f"{path.name} imports {names}"
