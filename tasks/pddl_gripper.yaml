task: pddl_gripper
version: 1
description: >-
  Gripper in PDDL with several rooms: a robot with two grippers carries balls to their goal rooms. Cost: number of actions.
per_tier: 20
seed: 3100
tiers:
  - {rooms: 2, balls: 2}
  - {rooms: 2, balls: 4}
  - {rooms: 3, balls: 4}
  - {rooms: 3, balls: 6}
  - {rooms: 4, balls: 6}
  - {rooms: 4, balls: 8}
  - {rooms: 5, balls: 9}
limits:
  generator: gripper
  reference_budget_s: 2
splits:
  train: {seed: 7003100, per_tier: 20}
  dev: {seed: 8003100, per_tier: 20}
