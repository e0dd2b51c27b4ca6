task: pddl_ferry
version: 1
description: >-
  Ferry in PDDL: a ferry holding one car at a time brings cars to their goal locations. Cost: number of actions.
per_tier: 20
seed: 3200
tiers:
  - {locations: 2, cars: 2}
  - {locations: 3, cars: 3}
  - {locations: 4, cars: 4}
  - {locations: 4, cars: 5}
  - {locations: 5, cars: 6}
  - {locations: 5, cars: 7}
  - {locations: 6, cars: 8}
limits:
  generator: ferry
  reference_budget_s: 2
splits:
  train: {seed: 7003200, per_tier: 20}
  dev: {seed: 8003200, per_tier: 20}
