"""Optimal one-to-one assignment by the Hungarian method (scipy's linear_sum_assignment)."""

from __future__ import annotations

from collections.abc import Sequence


def hungarian(costs: Sequence[Sequence[float]], *, maximize: bool = False) -> tuple[list[tuple[int, int]], float]:
    """Pairs (row, column) of a least-cost (or greatest, with maximize) matching and its total; rectangular allowed."""
    import numpy as np
    from scipy.optimize import linear_sum_assignment

    matrix = np.asarray(costs, dtype=float)
    if matrix.size == 0:
        return [], 0.0
    rows, cols = linear_sum_assignment(matrix, maximize=maximize)
    pairs = [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)]
    return pairs, float(matrix[rows, cols].sum())
