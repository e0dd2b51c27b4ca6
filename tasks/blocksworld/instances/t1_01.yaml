task: blocksworld
id: t1_01
tier: 1
seed: 120252
reference: {answer: 'Move D from 2 to 1

    Move E from 3 to 1

    Move A from 2 to 3

    Move E from 1 to 2

    Move D from 1 to 2

    Move B from 1 to 3

    Move D from 2 to 3

    Move E from 2 to 3

    Move C from 1 to 2

    Move E from 3 to 2', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [C, B]
- [A, D]
- [E]
goal:
- []
- [C, E]
- [A, B, D]
