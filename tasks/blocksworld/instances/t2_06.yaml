task: blocksworld
id: t2_06
tier: 2
seed: 220257
reference: {answer: 'Move E from 1 to 4

    Move C from 1 to 3

    Move A from 2 to 1

    Move C from 3 to 1

    Move D from 3 to 1

    Move B from 3 to 2

    Move D from 1 to 2

    Move E from 4 to 3', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [C, E]
- [A]
- [B, D]
- []
goal:
- [A, C]
- [B, D]
- [E]
