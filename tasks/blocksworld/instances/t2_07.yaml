task: blocksworld
id: t2_07
tier: 2
seed: 220258
reference: {answer: 'Move B from 3 to 2

    Move A from 1 to 3

    Move B from 2 to 3

    Move E from 1 to 3

    Move C from 2 to 1

    Move D from 4 to 1

    Move E from 3 to 1', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.013}
initial:
- [E, A]
- [C]
- [B]
- [D]
goal:
- [C, D, E]
- []
- [A, B]
