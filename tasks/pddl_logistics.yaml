task: pddl_logistics
version: 1
description: >-
  Logistics in PDDL: trucks within cities and airplanes between airports bring packages to their goals. Cost: number of actions.
per_tier: 20
seed: 3500
tiers:
  - {cities: 2, locations: 2, planes: 1, packages: 1}
  - {cities: 2, locations: 2, planes: 1, packages: 2}
  - {cities: 2, locations: 2, planes: 1, packages: 3}
  - {cities: 2, locations: 3, planes: 1, packages: 3}
  - {cities: 3, locations: 2, planes: 1, packages: 3}
  - {cities: 3, locations: 2, planes: 1, packages: 4}
  - {cities: 3, locations: 3, planes: 2, packages: 4}
limits:
  generator: logistics
  reference_budget_s: 2
splits:
  train: {seed: 7003500, per_tier: 20}
  dev: {seed: 8003500, per_tier: 20}
