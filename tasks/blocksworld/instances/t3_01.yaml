task: blocksworld
id: t3_01
tier: 3
seed: 320252
reference: {answer: 'Move B from 2 to 3

    Move A from 2 to 1

    Move B from 3 to 1

    Move D from 3 to 2

    Move B from 1 to 2

    Move E from 3 to 1

    Move F from 3 to 1

    Move B from 2 to 3

    Move F from 1 to 3', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- []
- [C, A, B]
- [F, E, D]
goal:
- [A, E]
- [C, D]
- [B, F]
