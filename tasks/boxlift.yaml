task: boxlift
version: 1
description: >-
  Boxes of integer weight, lifters of integer capacity; several lifters may combine on one box,
  a lifter lifts one box per step. Fewest steps, within the published greedy step budget.
  Tiers follow the published configurations (boxes, lifters, weight range, capacity range).
per_tier: 10
seed: 20250
tiers:
  - {boxes: 8, lifters: 3, weight: [10, 100], capacity: [40, 80]}
  - {boxes: 12, lifters: 4, weight: [20, 200], capacity: [30, 120]}
  - {boxes: 16, lifters: 5, weight: [30, 300], capacity: [40, 160]}
  - {boxes: 20, lifters: 6, weight: [40, 400], capacity: [50, 200]}
  - {boxes: 24, lifters: 6, weight: [40, 400], capacity: [50, 200]}
  - {boxes: 8, lifters: 4, weight: [10, 100], capacity: [40, 80]}
  - {boxes: 12, lifters: 5, weight: [20, 200], capacity: [30, 120]}
  - {boxes: 16, lifters: 6, weight: [30, 300], capacity: [40, 160]}
  - {boxes: 20, lifters: 7, weight: [40, 400], capacity: [50, 200]}
  - {boxes: 24, lifters: 7, weight: [40, 400], capacity: [50, 200]}
  - {boxes: 28, lifters: 6, weight: [40, 400], capacity: [50, 200]}
  - {boxes: 28, lifters: 7, weight: [40, 400], capacity: [50, 200]}
  - {boxes: 32, lifters: 6, weight: [60, 600], capacity: [70, 250]}
  - {boxes: 32, lifters: 7, weight: [60, 600], capacity: [70, 250]}
splits:
  train: {seed: 70000000, per_tier: 10}
  dev: {seed: 90000000, per_tier: 10}
