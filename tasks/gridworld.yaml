task: gridworld
version: 1
description: >-
  One robot on a grid of cells C{r},{c} visits every goal cell, never entering an obstacle;
  fewest moves. Tier parameters are the published configurations (rows, cols, goals, obstacles).
per_tier: 20
seed: 5000000
tiers:
  - {rows: 4, cols: 4, goals: 4, obstacles: 5}
  - {rows: 4, cols: 5, goals: 4, obstacles: 5}
  - {rows: 5, cols: 5, goals: 4, obstacles: 5}
  - {rows: 5, cols: 5, goals: 6, obstacles: 8}
  - {rows: 5, cols: 6, goals: 7, obstacles: 10}
  - {rows: 6, cols: 6, goals: 7, obstacles: 10}
  - {rows: 6, cols: 7, goals: 7, obstacles: 10}
limits: {}
splits:
  train: {seed: 50000000, per_tier: 20}
  dev: {seed: 60000000, per_tier: 10}
