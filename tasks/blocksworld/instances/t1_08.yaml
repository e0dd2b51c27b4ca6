task: blocksworld
id: t1_08
tier: 1
seed: 120259
reference: {answer: 'Move E from 1 to 3

    Move C from 2 to 1

    Move E from 3 to 1

    Move D from 2 to 1

    Move A from 3 to 2

    Move D from 1 to 2', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [E]
- [D, C]
- [B, A]
goal:
- [C, E]
- [A, D]
- [B]
