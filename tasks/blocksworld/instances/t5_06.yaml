task: blocksworld
id: t5_06
tier: 5
seed: 520257
reference: {answer: 'Move B from 1 to 3

    Move G from 2 to 3

    Move E from 2 to 3

    Move A from 2 to 1

    Move E from 3 to 2

    Move G from 3 to 2

    Move B from 3 to 1

    Move D from 3 to 1', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [B]
- [C, A, E, G]
- [F, D]
goal:
- [A, B, D]
- [C, E, G]
- [F]
