task: blocksworld
id: t4_01
tier: 4
seed: 420252
reference: {answer: 'Move A from 1 to 3

    Move F from 4 to 1

    Move E from 2 to 1

    Move D from 2 to 1

    Move B from 2 to 3

    Move D from 1 to 3

    Move C from 4 to 2

    Move E from 1 to 2', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [A]
- [B, D, E]
- []
- [C, F]
goal:
- [F]
- [C, E]
- [A, B, D]
