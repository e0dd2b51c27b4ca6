task: blocksworld
id: t7_04
tier: 7
seed: 720255
reference: {answer: 'Move G from 1 to 3

    Move D from 1 to 3

    Move C from 2 to 1

    Move A from 2 to 1

    Move E from 2 to 1

    Move D from 3 to 2

    Move G from 3 to 1

    Move F from 3 to 2

    Move G from 1 to 2

    Move E from 1 to 2

    Move B from 3 to 2

    Move A from 1 to 2

    Move H from 3 to 1

    Move A from 2 to 3

    Move B from 2 to 3

    Move E from 2 to 3

    Move H from 1 to 3', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.018}
initial:
- [D, G]
- [E, A, C]
- [H, B, F]
goal:
- [C]
- [D, F, G]
- [A, B, E, H]
