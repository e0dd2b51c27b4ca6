task: blocksworld
id: t3_03
tier: 3
seed: 320254
reference: {answer: 'Move D from 2 to 1

    Move A from 2 to 3

    Move D from 1 to 3

    Move C from 1 to 2

    Move D from 3 to 2

    Move E from 1 to 2

    Move F from 1 to 2

    Move A from 3 to 1

    Move B from 3 to 1

    Move F from 2 to 3', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [F, E, C]
- [A, D]
- [B]
goal:
- [A, B]
- [C, D, E]
- [F]
