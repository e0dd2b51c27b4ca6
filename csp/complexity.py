"""The Symbolic Complexity Checker: does a TaskLLM program search or compute, or only print an answer?

Two scorers share one report shape:

- `ast` (default) reads the syntax tree, so strings and comments never count. It looks for
  search (loops, comprehensions, recursion, queues and heaps, itertools, graph search),
  symbolic computation (constraint and optimisation solvers, expression evaluation) and
  numerical computation (arithmetic), and flags a program that only prints literals as
  hard-coded (score 0 whatever else it contains).
- `paper` reproduces the published formula for ablations: regex hits of loop, branch and try
  keywords in the raw source (so "format" counts as a loop and a comment full of "if" counts as
  branches) plus a quarter point per binary operation in the tree; complex enough above 2.
"""

from __future__ import annotations

import ast
import re
from collections import Counter
from typing import Literal

from pydantic import BaseModel, Field

ScorerName = Literal["ast", "paper"]
LOW_SCORE_NOTE = "The code may not be complex enough to carry out symbolic computing."

THRESHOLD = {"ast": 2.0, "paper": 2.0}

# Modules whose use means the program hands the problem to a solver or a search library.
SOLVER_MODULES = {"ortools", "pulp", "z3", "sympy", "cvxpy", "pyomo", "mip", "scipy.optimize", "pysat", "constraint"}
GRAPH_MODULES = {"networkx", "igraph", "scipy.sparse.csgraph"}
QUEUE_NAMES = {"heapq", "heappush", "heappop", "deque", "PriorityQueue", "Queue", "SimpleQueue"}
ITERTOOLS_FUNCS = {"permutations", "combinations", "product", "combinations_with_replacement", "chain", "islice"}
# Calls that only move data to the output; a program made of these and literals is hard-coded.
OUTPUT_CALLS = {"print", "str", "repr", "json.dumps", "dumps", "format", "join", "len", "list", "dict", "tuple"}


class ComplexityReport(BaseModel):
    """What the checker found in a program, its score and the one-paragraph summary SteerLLM reads."""

    scorer: ScorerName
    score: float
    threshold: float
    complex_enough: bool
    hard_coded: bool = False
    features: dict[str, int] = Field(default_factory=dict)
    summary: str


def score_program(code: str, scorer: ScorerName = "ast") -> ComplexityReport:
    """Score a program with the named scorer."""
    if scorer == "paper":
        return paper_score(code)
    if scorer == "ast":
        return ast_score(code)
    raise ValueError(f"unknown complexity scorer {scorer!r}; choose 'ast' or 'paper'")


# -- the published formula ------------------------------------------------------------------
def paper_score(code: str) -> ComplexityReport:
    """The published regex formula, with its blind spots kept on purpose (for the ablation)."""
    try:
        tree = ast.parse(code)
    except (SyntaxError, ValueError):
        return ComplexityReport(scorer="paper", score=0.0, threshold=THRESHOLD["paper"], complex_enough=False,
                                summary=f"Invalid Python code. Complexity score: 0. {LOW_SCORE_NOTE}")
    loops = len(re.findall(r"for|while", code))
    branches = len(re.findall(r"if|elif|else", code))
    tries = len(re.findall(r"try|except", code))
    binops = sum(isinstance(node, ast.BinOp) for node in ast.walk(tree))
    score = loops + branches + tries + 0.25 * binops
    enough = score > THRESHOLD["paper"]
    features = {"loop_words": loops, "branch_words": branches, "try_words": tries, "binary_ops": binops}
    summary = f"Complexity score: {score:g} (loop words {loops}, branch words {branches}, try words {tries}, " \
              f"binary operations {binops})."
    if not enough:
        summary += " " + LOW_SCORE_NOTE
    return ComplexityReport(scorer="paper", score=score, threshold=THRESHOLD["paper"], complex_enough=enough,
                            features=features, summary=summary)


# -- the syntax-tree scorer -------------------------------------------------------------------
class _Features(ast.NodeVisitor):
    """Counts the constructs that show search or computation, ignoring strings and comments."""

    def __init__(self) -> None:
        self.counts: Counter[str] = Counter()
        self.function_stack: list[str] = []
        self.calls: list[str] = []
        self.imported: set[str] = set()

    def visit_Import(self, node: ast.Import) -> None:
        for alias in node.names:
            self._import(alias.name)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        module = node.module or ""
        self._import(module)
        for alias in node.names:
            if module == "itertools" and alias.name in ITERTOOLS_FUNCS:
                self.counts["itertools"] += 1
            if alias.name in QUEUE_NAMES:
                self.counts["queue_or_heap"] += 1

    def _import(self, module: str) -> None:
        self.imported.add(module)
        if any(module == m or module.startswith(m + ".") for m in SOLVER_MODULES):
            self.counts["solver_library"] += 1
        if any(module == m or module.startswith(m + ".") for m in GRAPH_MODULES):
            self.counts["graph_library"] += 1
        if module in {"heapq", "queue"}:
            self.counts["queue_or_heap"] += 1

    def visit_For(self, node: ast.For | ast.AsyncFor) -> None:
        self.counts["loops"] += 1
        self.generic_visit(node)

    visit_AsyncFor = visit_For

    def visit_While(self, node: ast.While) -> None:
        self.counts["loops"] += 1
        # A while loop that pops from a frontier is the shape of BFS, DFS and best-first search.
        if any(isinstance(n, ast.Call) and _call_name(n).split(".")[-1] in {"pop", "popleft", "heappop", "get"}
               for n in ast.walk(node)):
            self.counts["frontier_search"] += 1
        self.generic_visit(node)

    def _comprehension(self, node: ast.AST) -> None:
        self.counts["comprehensions"] += 1
        self.generic_visit(node)

    visit_ListComp = visit_SetComp = visit_DictComp = visit_GeneratorExp = _comprehension

    def visit_If(self, node: ast.If) -> None:
        self.counts["branches"] += 1
        self.generic_visit(node)

    def visit_BinOp(self, node: ast.BinOp) -> None:
        self.counts["arithmetic"] += 1
        self.generic_visit(node)

    def visit_AugAssign(self, node: ast.AugAssign) -> None:
        self.counts["arithmetic"] += 1
        self.generic_visit(node)

    def visit_FunctionDef(self, node: ast.FunctionDef | ast.AsyncFunctionDef) -> None:
        self.counts["functions"] += 1
        self.function_stack.append(node.name)
        self.generic_visit(node)
        self.function_stack.pop()

    visit_AsyncFunctionDef = visit_FunctionDef

    def visit_Call(self, node: ast.Call) -> None:
        name = _call_name(node)
        self.calls.append(name)
        last = name.split(".")[-1]
        if self.function_stack and last == self.function_stack[-1]:
            self.counts["recursion"] += 1
        if name.startswith("itertools.") and last in ITERTOOLS_FUNCS:
            self.counts["itertools"] += 1
        if last in {"heappush", "heappop", "deque", "PriorityQueue"}:
            self.counts["queue_or_heap"] += 1
        if name in {"eval", "exec"}:
            self.counts["expression_eval"] += 1
        if name.startswith(("nx.", "networkx.")):
            self.counts["graph_search"] += 1
        self.generic_visit(node)


def _call_name(node: ast.Call) -> str:
    parts: list[str] = []
    func: ast.AST = node.func
    while isinstance(func, ast.Attribute):
        parts.append(func.attr)
        func = func.value
    if isinstance(func, ast.Name):
        parts.append(func.id)
    return ".".join(reversed(parts))


def _is_hard_coded(tree: ast.Module, features: Counter[str], calls: list[str]) -> bool:
    """True when the program computes nothing: no control flow, no solver, only output calls."""
    computing = ("loops", "comprehensions", "recursion", "solver_library", "graph_library", "itertools",
                 "queue_or_heap", "expression_eval", "functions", "arithmetic")
    if any(features[k] for k in computing):
        return False
    if any(c.split(".")[-1] not in OUTPUT_CALLS and c not in OUTPUT_CALLS for c in calls):
        return False
    return any(c == "print" or c.endswith("write") for c in calls) or not calls


# Weight of each feature and the most that feature can contribute: several loops are no more
# "search" than one nested search, so contributions saturate.
_WEIGHTS: dict[str, tuple[float, float]] = {
    "loops": (1.0, 3.0),
    "frontier_search": (1.5, 1.5),
    "comprehensions": (0.5, 1.5),
    "recursion": (2.0, 2.0),
    "queue_or_heap": (1.0, 1.5),
    "itertools": (1.5, 1.5),
    "graph_library": (1.0, 1.0),
    "graph_search": (1.0, 1.0),
    "solver_library": (3.0, 3.0),
    "expression_eval": (0.5, 0.5),
    "branches": (0.25, 1.0),
    "arithmetic": (0.1, 1.0),
    "functions": (0.25, 0.5),
}


def ast_score(code: str) -> ComplexityReport:
    """Score a program by what its syntax tree does (strings and comments never count)."""
    threshold = THRESHOLD["ast"]
    try:
        tree = ast.parse(code)
    except (SyntaxError, ValueError) as exc:
        return ComplexityReport(scorer="ast", score=0.0, threshold=threshold, complex_enough=False,
                                summary=f"The program does not parse ({exc.__class__.__name__}). {LOW_SCORE_NOTE}")
    visitor = _Features()
    visitor.visit(tree)
    counts = visitor.counts
    hard_coded = _is_hard_coded(tree, counts, visitor.calls)
    score = 0.0 if hard_coded else sum(min(w * counts[k], cap) for k, (w, cap) in _WEIGHTS.items())
    enough = score >= threshold and not hard_coded
    found = []
    search = [k for k in ("loops", "frontier_search", "comprehensions", "recursion", "queue_or_heap", "itertools",
                          "graph_search") if counts[k]]
    if search:
        found.append("SEARCH: " + ", ".join(f"{k.replace('_', ' ')} x{counts[k]}" for k in search))
    symbolic = [k for k in ("solver_library", "graph_library", "expression_eval") if counts[k]]
    if symbolic:
        found.append("SYMBOLIC: " + ", ".join(k.replace("_", " ") for k in symbolic))
    if counts["arithmetic"]:
        found.append(f"NUMERICAL: {counts['arithmetic']} arithmetic operations")
    if hard_coded:
        found.append("HARD-CODED: the program only prints literal values; it computes nothing")
    summary = "; ".join(found) if found else "No search, symbolic or numerical computation found"
    summary += f". Complexity score: {score:.2f} (threshold {threshold:g})."
    if not enough:
        summary += " " + LOW_SCORE_NOTE
    return ComplexityReport(scorer="ast", score=round(score, 4), threshold=threshold, complex_enough=enough,
                            hard_coded=hard_coded, features=dict(counts), summary=summary)
