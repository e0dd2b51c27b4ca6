task: pddl_blocksworld
version: 1
description: >-
  The native Blocksworld instances (tasks/blocksworld, same ids) in PDDL: blocks on a fixed set of
  stacks with no table, goal towers exact and the other stacks empty. Same problems, so the same
  optimal costs. Cost: number of moves.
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
  generator: native_blocksworld
  reference_budget_s: 2
  # LM-cut alone does not prove the larger instances in time; iPDB's A* does (every instance proven).
  proof_fallback: {search: astar(ipdb()), budget_s: 45}
splits:
  train: {seed: 7000000, per_tier: 10}
