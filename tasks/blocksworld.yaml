task: blocksworld
version: 1
description: >-
  Restack lettered blocks into alphabetical towers on three goal stacks, moving one top block at a
  time between a fixed set of stacks (no table, no new stacks). A fourth initial stack, where
  present, must end empty. Cost: number of moves.
per_tier: 10
seed: 20250
tiers:
  - {blocks: 5, stacks: 3}
  - {blocks: 5, stacks: 4}
  - {blocks: 6, stacks: 3}
  - {blocks: 6, stacks: 4}
  - {blocks: 7, stacks: 3}
  - {blocks: 7, stacks: 4}
  - {blocks: 8, stacks: 3}
  - {blocks: 8, stacks: 4}
  - {blocks: 9, stacks: 3}
  - {blocks: 9, stacks: 4}
  - {blocks: 10, stacks: 3}
  - {blocks: 10, stacks: 4}
  - {blocks: 11, stacks: 3}
  - {blocks: 11, stacks: 4}
limits:
  goal_stacks: 3
splits:
  train: {seed: 7000000, per_tier: 10}
  dev: {seed: 8000000, per_tier: 10}
