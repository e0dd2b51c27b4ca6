task: blocksworld
id: t6_03
tier: 6
seed: 620254
reference: {answer: 'Move F from 4 to 3

    Move D from 1 to 3

    Move G from 2 to 3

    Move A from 4 to 2

    Move E from 1 to 4

    Move B from 1 to 2

    Move G from 3 to 1

    Move D from 3 to 2

    Move F from 3 to 2

    Move E from 4 to 3', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [B, E, D]
- [G]
- [C]
- [A, F]
goal:
- [G]
- [A, B, D, F]
- [C, E]
