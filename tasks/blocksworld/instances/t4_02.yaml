task: blocksworld
id: t4_02
tier: 4
seed: 420253
reference: {answer: 'Move F from 2 to 4

    Move B from 1 to 2

    Move A from 3 to 1

    Move C from 3 to 2

    Move E from 3 to 4

    Move D from 3 to 2

    Move A from 1 to 3

    Move E from 4 to 3

    Move F from 4 to 3', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [B]
- [F]
- [D, E, C, A]
- []
goal:
- []
- [B, C, D]
- [A, E, F]
