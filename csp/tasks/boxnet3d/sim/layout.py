"""Geometry of the BoxNet-3D table: arm bases, workspace regions, border zones and their slots."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

ARM_SPACING = 0.45  # metres between neighbouring arm bases along x
BORDER_WIDTH = 0.10  # width of the strip two neighbours share
Y_MIN, Y_MAX = -0.15, 0.32  # zones span the whole band the arms reach, so most slipped boxes stay reachable
PLACE_Y = (-0.05, 0.30)  # generated boxes and bowls stay in this inner band
BASE_Y = -0.42  # arm bases stand behind the band, where IK stays well conditioned
BOX_SIZE = 0.05
BOWL_RADIUS = 0.055
BOWL_HEIGHT = 0.01
BORDER_SLOTS_Y = (0.0, 0.085, 0.17, 0.255)  # where an arm drops a box on a border: capacity 4

# Hue-distinct colours, so the camera can tell them apart by hue alone.
COLORS: dict[str, tuple[float, float, float]] = {
    "red": (0.9, 0.1, 0.1),
    "yellow": (0.9, 0.85, 0.1),
    "green": (0.1, 0.75, 0.1),
    "cyan": (0.1, 0.8, 0.85),
    "blue": (0.1, 0.2, 0.9),
    "magenta": (0.85, 0.1, 0.85),
}


def arm_name(i: int) -> str:
    return f"arm_{i + 1}"


def region_name(i: int) -> str:
    return f"region_{i + 1}"


def border_name(i: int) -> str:
    """The border between arm i and arm i+1 (0-based i)."""
    return f"border_{i + 1}_{i + 2}"


def table_extent(n_arms: int) -> tuple[float, float, float, float]:
    """[xmin, ymin, xmax, ymax] of the band covered by regions and borders."""
    return (0.0, Y_MIN, n_arms * ARM_SPACING, Y_MAX)


def arm_bases(n_arms: int) -> dict[str, list[float]]:
    return {arm_name(i): [round((i + 0.5) * ARM_SPACING, 4), BASE_Y] for i in range(n_arms)}


def zones(n_arms: int) -> dict[str, dict]:
    """Every zone: name -> {kind, rect, arms}; regions and borders tile the band exactly."""
    half = BORDER_WIDTH / 2
    out: dict[str, dict] = {}
    for i in range(n_arms):
        x0 = i * ARM_SPACING + (half if i > 0 else 0.0)
        x1 = (i + 1) * ARM_SPACING - (half if i < n_arms - 1 else 0.0)
        out[region_name(i)] = {"kind": "region", "rect": [round(x0, 4), Y_MIN, round(x1, 4), Y_MAX],
                               "arms": [arm_name(i)]}
        if i < n_arms - 1:
            xb = (i + 1) * ARM_SPACING
            out[border_name(i)] = {"kind": "border", "rect": [round(xb - half, 4), Y_MIN, round(xb + half, 4), Y_MAX],
                                   "arms": [arm_name(i), arm_name(i + 1)]}
    return out


def zone_at(zone_rects: Mapping[str, Sequence[float]], xy: Sequence[float]) -> str | None:
    """The zone whose rectangle holds point xy (borders win on shared edges), else None."""
    x, y = float(xy[0]), float(xy[1])
    hits = [name for name, r in zone_rects.items() if r[0] <= x <= r[2] and r[1] <= y <= r[3]]
    if not hits:
        return None
    hits.sort(key=lambda n: (not n.startswith("border"), n))
    return hits[0]


def border_slots(rect: Sequence[float]) -> list[tuple[float, float]]:
    """Drop positions on a border strip, centred in x."""
    xc = (rect[0] + rect[2]) / 2
    return [(xc, y) for y in BORDER_SLOTS_Y]
