task: boxnet_v2
version: 1
description: >-
  Boxes box1..boxN slide between adjacent cells C{r},{c} of a grid with one arm per cell; at most
  one box leaves a cell per step; fewest states from the initial to the goal state. Tier
  parameters are the published configurations (rows, cols, min and max boxes); start cells and
  goal cells are each drawn without repetition.
per_tier: 20
seed: 2000000
tiers:
  - {rows: 4, cols: 8, min_boxes: 4, max_boxes: 6}
  - {rows: 4, cols: 6, min_boxes: 4, max_boxes: 6}
  - {rows: 3, cols: 6, min_boxes: 4, max_boxes: 6}
  - {rows: 2, cols: 8, min_boxes: 4, max_boxes: 6}
  - {rows: 5, cols: 5, min_boxes: 4, max_boxes: 8}
  - {rows: 2, cols: 8, min_boxes: 3, max_boxes: 5}
  - {rows: 2, cols: 6, min_boxes: 3, max_boxes: 5}
limits: {}
splits:
  train: {seed: 20000000, per_tier: 20}
  dev: {seed: 21000000, per_tier: 10}
