task: blocksworld
id: t6_04
tier: 6
seed: 620255
reference: {answer: 'Move F from 1 to 2

    Move E from 1 to 2

    Move B from 3 to 4

    Move A from 1 to 3

    Move E from 2 to 3

    Move F from 2 to 3

    Move G from 2 to 3

    Move B from 4 to 2

    Move C from 4 to 2

    Move D from 4 to 1', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.013}
initial:
- [A, E, F]
- [G]
- [B]
- [D, C]
goal:
- [D]
- [B, C]
- [A, E, F, G]
