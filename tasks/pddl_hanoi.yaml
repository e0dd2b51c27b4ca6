task: pddl_hanoi
version: 1
description: >-
  Towers of Hanoi in PDDL from a random legal configuration to another, on three or four pegs. Cost: number of moves.
per_tier: 20
seed: 3400
tiers:
  - {pegs: 3, discs: 2}
  - {pegs: 3, discs: 3}
  - {pegs: 4, discs: 3}
  - {pegs: 3, discs: 4}
  - {pegs: 4, discs: 4}
  - {pegs: 3, discs: 5}
  - {pegs: 3, discs: 6}
limits:
  generator: hanoi
  reference_budget_s: 2
splits:
  train: {seed: 7003400, per_tier: 20}
  dev: {seed: 8003400, per_tier: 20}
