"""The Symbolic Complexity Checker on small programs of each kind, both scorers."""

import pytest

from csp.complexity import LOW_SCORE_NOTE, score_program

HARD_CODED_WITH_COMMENT = '''# Found by hand: for each block, if it is the top one move it, else wait; format the lines
# and print them while checking nothing.
print("Move C from 1 to 3")
print("Move B from 2 to 3")
'''

PERMUTATION_SEARCH = '''import itertools
weights = [3, 1, 2]
best = None
for order in itertools.permutations(weights):
    if best is None or order < best:
        best = order
print(best)
'''

BFS = '''from collections import deque
grid = {(0, 0): 0}
frontier = deque([(0, 0)])
seen = {(0, 0)}
while frontier:
    cell = frontier.popleft()
    for dr, dc in ((1, 0), (0, 1)):
        nxt = (cell[0] + dr, cell[1] + dc)
        if nxt not in seen and max(nxt) < 4:
            seen.add(nxt)
            frontier.append(nxt)
print(len(seen))
'''

CP_SAT = '''from ortools.sat.python import cp_model
m = cp_model.CpModel()
x = m.NewIntVar(0, 10, "x")
m.Add(x * 2 >= 7)
m.Minimize(x)
s = cp_model.CpSolver()
s.Solve(m)
print(s.Value(x))
'''

RECURSION = '''def solve(n):
    return 1 if n == 0 else n * solve(n - 1)
print(solve(5))
'''

STRING_WITH_KEYWORDS = '''text = "for while if elif else try except for for for"
print(text)
'''


def test_paper_scorer_is_fooled_by_comments_and_the_syntax_tree_scorer_is_not():
    paper_hard, paper_search = score_program(HARD_CODED_WITH_COMMENT, "paper"), score_program(PERMUTATION_SEARCH, "paper")
    assert paper_hard.score == 5.0 and paper_hard.complex_enough
    assert paper_search.score == 2.0 and not paper_search.complex_enough
    ast_hard, ast_search = score_program(HARD_CODED_WITH_COMMENT), score_program(PERMUTATION_SEARCH)
    assert ast_hard.hard_coded and ast_hard.score == 0 and not ast_hard.complex_enough
    assert ast_search.complex_enough and ast_search.score > ast_hard.score
    assert LOW_SCORE_NOTE in ast_hard.summary and "HARD-CODED" in ast_hard.summary


@pytest.mark.parametrize("program, feature", [
    (BFS, "frontier_search"), (CP_SAT, "solver_library"), (RECURSION, "recursion"),
    (PERMUTATION_SEARCH, "itertools"),
])
def test_each_kind_of_computation_is_recognised_and_complex_enough(program, feature):
    report = score_program(program)
    assert report.features.get(feature, 0) >= 1
    assert report.complex_enough and not report.hard_coded


def test_strings_do_not_count_for_the_tree_scorer_but_do_for_the_paper_scorer():
    assert score_program(STRING_WITH_KEYWORDS).hard_coded
    assert score_program(STRING_WITH_KEYWORDS, "paper").score >= 9


def test_unparseable_program_scores_zero_with_a_reason():
    report = score_program("def broken(:\n")
    assert report.score == 0 and not report.complex_enough and "does not parse" in report.summary
    assert score_program("def broken(:\n", "paper").score == 0


def test_arithmetic_alone_is_numerical_but_not_enough():
    report = score_program("x = 3 * 4 + 2\nprint(x)\n")
    assert not report.hard_coded and report.features["arithmetic"] == 2 and not report.complex_enough


def test_unknown_scorer_is_rejected():
    with pytest.raises(ValueError, match="unknown complexity scorer"):
        score_program("print(1)", "regex")  # type: ignore[arg-type]  # a name outside ScorerName, on purpose
