task: shape_formation
version: 2
description: >-
  One arm moves colour boxes onto target outlines (circles, then triangles, squares and lines),
  spread evenly, clear of bowls and of each other, within the time limit; least total time.
  Every number is fixed in csp/tasks/shape_formation/README.md.
per_tier: 20
seed: 7000000
tiers:
  - {shapes: [circle, circle], boxes: [3, 3], bowls: 1, t_max: 25}
  - {shapes: [circle, circle], boxes: [4, 4], bowls: 2, t_max: 25}
  - {shapes: [circle, circle], boxes: [5, 5], bowls: 3, t_factor: 1.2}
  - {shapes: [circle, triangle], boxes: [5, 6], bowls: 3, t_factor: 1.2}
  - {shapes: [circle, square, line], boxes: [5, 6, 4], bowls: 3, t_factor: 1.2}
  - {shapes: [circle, triangle, square], boxes: [5, 6, 6], bowls: 4, t_factor: 1.2}
  - {shapes: [circle, triangle, square, line], boxes: [5, 6, 6, 4], bowls: 4, t_factor: 1.2}
limits:
  table: [0.0, 0.0, 1.2, 0.8]
  box_size: 0.04
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
  on_shape_tolerance: 0.004
  phases: 5
  gap: [0.10, 0.14]
  bowl_radius: [0.04, 0.07]
  shape_clearance: 0.08
splits:
  train: {seed: 70000000, per_tier: 20}
  dev: {seed: 80000000, per_tier: 10}
