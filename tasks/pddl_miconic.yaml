task: pddl_miconic
version: 1
description: >-
  Miconic (STRIPS) in PDDL: an elevator brings passengers from their origin floors to their destinations. Cost: number of actions.
per_tier: 20
seed: 3300
tiers:
  - {floors: 3, passengers: 2}
  - {floors: 4, passengers: 3}
  - {floors: 5, passengers: 4}
  - {floors: 6, passengers: 5}
  - {floors: 7, passengers: 6}
  - {floors: 8, passengers: 7}
  - {floors: 9, passengers: 8}
limits:
  generator: miconic
  reference_budget_s: 2
splits:
  train: {seed: 7003300, per_tier: 20}
  dev: {seed: 8003300, per_tier: 20}
