task: blocksworld
id: t8_06
tier: 8
seed: 820257
reference: {answer: 'Move G from 1 to 4

    Move F from 1 to 4

    Move C from 2 to 4

    Move E from 2 to 4

    Move D from 3 to 1

    Move B from 3 to 4

    Move H from 3 to 1

    Move A from 3 to 2

    Move B from 4 to 2

    Move E from 4 to 2

    Move C from 4 to 3

    Move F from 4 to 2

    Move H from 1 to 2

    Move G from 4 to 1', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.022}
initial:
- [F, G]
- [E, C]
- [A, H, B, D]
- []
goal:
- [D, G]
- [A, B, E, F, H]
- [C]
