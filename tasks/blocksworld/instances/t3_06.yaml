task: blocksworld
id: t3_06
tier: 3
seed: 320257
reference: {answer: 'Move A from 1 to 2

    Move C from 3 to 1

    Move A from 2 to 1

    Move D from 2 to 1

    Move B from 2 to 3

    Move D from 1 to 3

    Move E from 2 to 3

    Move A from 1 to 3

    Move F from 2 to 1

    Move A from 3 to 2

    Move E from 3 to 2

    Move F from 1 to 2', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [A]
- [F, E, B, D]
- [C]
goal:
- [C]
- [A, E, F]
- [B, D]
