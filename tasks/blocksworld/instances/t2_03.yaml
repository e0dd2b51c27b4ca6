task: blocksworld
id: t2_03
tier: 2
seed: 220254
reference: {answer: 'Move B from 2 to 1

    Move D from 3 to 4

    Move E from 3 to 1

    Move A from 3 to 2

    Move E from 1 to 3

    Move B from 1 to 2

    Move D from 4 to 2

    Move C from 4 to 1', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- []
- [B]
- [A, E, D]
- [C]
goal:
- [C]
- [A, B, D]
- [E]
