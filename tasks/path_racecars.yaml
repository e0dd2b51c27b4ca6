task: path_racecars
version: 1
description: >-
  Disk cars (radius 0.3 m) cross a 20 x 10 m track from the left edge to goal regions on the right
  edge around convex obstacles; v_max 2 m/s; makespan is the cost. Tiers add cars and obstacles,
  narrow the gaps between obstacles and tighten T.
per_tier: 20
seed: 5100000
tiers:
  - {cars: 1, obstacles: 3, size: [1.2, 2.2], gap: 1.6, t_max: 12.0}
  - {cars: 1, obstacles: 5, size: [1.2, 2.4], gap: 1.4, t_max: 12.0}
  - {cars: 2, obstacles: 5, size: [1.2, 2.4], gap: 1.3, t_max: 12.0}
  - {cars: 2, obstacles: 6, size: [1.4, 2.6], gap: 1.2, t_max: 11.5}
  - {cars: 3, obstacles: 6, size: [1.4, 2.6], gap: 1.1, t_max: 11.5}
  - {cars: 3, obstacles: 7, size: [1.4, 2.6], gap: 1.0, t_max: 11.0}
  - {cars: 4, obstacles: 8, size: [1.4, 2.5], gap: 0.9, t_max: 11.0}
limits:
  v_max: 2.0
  radius: 0.3
splits:
  train: {seed: 5900000, per_tier: 20}
  dev: {seed: 5800000, per_tier: 10}
