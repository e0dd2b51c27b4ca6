"""Exact 2D geometry shared by the motion tasks: swept disks, moving disks, inflation, visibility graphs."""

from csp.geometry.inflate import inflate_inner, inflate_outer
from csp.geometry.predicates import (
    Point,
    Polygon,
    disk_in_workspace,
    first_contact,
    moving_disks_min_distance,
    point_polygon_distance,
    segment_polygon_distance,
    swept_disk_hits_polygon,
)
from csp.geometry.timing import path_length, time_parameterise
from csp.geometry.trajectory import first_separation_violation, position_at, segment_index_at
from csp.geometry.visibility import VisibilityGraph, closest_point_in_rect

__all__ = [
    "Point",
    "Polygon",
    "VisibilityGraph",
    "closest_point_in_rect",
    "disk_in_workspace",
    "first_contact",
    "first_separation_violation",
    "inflate_inner",
    "inflate_outer",
    "moving_disks_min_distance",
    "path_length",
    "point_polygon_distance",
    "position_at",
    "segment_index_at",
    "segment_polygon_distance",
    "swept_disk_hits_polygon",
    "time_parameterise",
]
