task: blocksworld
id: t1_06
tier: 1
seed: 120257
reference: {answer: 'Move E from 1 to 3

    Move B from 1 to 2

    Move E from 3 to 2

    Move A from 3 to 1

    Move C from 3 to 2

    Move D from 3 to 1

    Move C from 2 to 3

    Move E from 2 to 1', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [B, E]
- []
- [D, C, A]
goal:
- [A, D, E]
- [B]
- [C]
