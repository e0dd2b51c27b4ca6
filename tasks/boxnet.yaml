task: boxnet
version: 2
description: >-
  Robot arms, one per unit square of a rows x cols grid, push the blue, red and green boxes to
  neighbouring squares and into the same-colour targets; fewest steps, then fewest actions.
  Tier parameters are the published grid sizes (rows, cols); box and target squares are drawn
  uniformly and independently.
per_tier: 20
seed: 1000000
tiers:
  - {rows: 1, cols: 2}
  - {rows: 1, cols: 3}
  - {rows: 1, cols: 4}
  - {rows: 2, cols: 2}
  - {rows: 2, cols: 3}
  - {rows: 2, cols: 4}
  - {rows: 4, cols: 4}
limits: {}
splits:
  train: {seed: 10000000, per_tier: 20}
  dev: {seed: 11000000, per_tier: 10}
