task: path_racecars
version: 2
description: >-
  Disk cars (radius 0.3 m) cross a 20 x 10 m track from the left edge to goal regions on the right
  edge around convex obstacles; v_max 2 m/s; makespan is the cost. Tiers add cars and obstacles
  and narrow the gaps between obstacles; T is 1.25 x each instance's lower bound (from version 2).
per_tier: 20
seed: 5100000
tiers:
  - {cars: 1, obstacles: 3, size: [1.2, 2.2], gap: 1.6}
  - {cars: 1, obstacles: 5, size: [1.2, 2.4], gap: 1.4}
  - {cars: 2, obstacles: 5, size: [1.2, 2.4], gap: 1.3}
  - {cars: 2, obstacles: 6, size: [1.4, 2.6], gap: 1.2}
  - {cars: 3, obstacles: 6, size: [1.4, 2.6], gap: 1.1}
  - {cars: 3, obstacles: 7, size: [1.4, 2.6], gap: 1.0}
  - {cars: 4, obstacles: 8, size: [1.4, 2.5], gap: 0.9}
splits:
  train: {seed: 5900000, per_tier: 20}
  dev: {seed: 5800000, per_tier: 10}
