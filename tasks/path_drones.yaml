task: path_drones
version: 2
description: >-
  Disk drones (radius 0.15 m) fly through the one hole of a wall across a 10 x 6 m room, keeping
  d_wall = 0.1 m from obstacles and d_safe = 0.5 m between centres; v_max 2 m/s; makespan is the
  cost. Tiers add drones and obstacles and
  narrow the hole; T is 1.25 x each instance's lower bound (from version 2).
per_tier: 20
seed: 5200000
tiers:
  - {drones: 2, obstacles: 0, hole: [0.8, 0.95]}
  - {drones: 3, obstacles: 0, hole: [0.75, 0.95]}
  - {drones: 4, obstacles: 1, hole: [0.7, 0.9]}
  - {drones: 5, obstacles: 2, hole: [0.65, 0.85]}
  - {drones: 6, obstacles: 2, hole: [0.6, 0.8]}
  - {drones: 7, obstacles: 3, hole: [0.6, 0.75]}
  - {drones: 8, obstacles: 4, hole: [0.55, 0.7]}
splits:
  train: {seed: 5910000, per_tier: 20}
  dev: {seed: 5810000, per_tier: 10}
