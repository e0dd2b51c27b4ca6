task: blocksworld
id: t14_01
tier: 14
seed: 1420252
reference: {answer: 'Move C from 1 to 4

    Move J from 1 to 4

    Move B from 3 to 4

    Move A from 1 to 4

    Move F from 3 to 1

    Move K from 2 to 3

    Move I from 2 to 1

    Move H from 2 to 3

    Move E from 2 to 3

    Move A from 4 to 2

    Move B from 4 to 2

    Move J from 4 to 1

    Move C from 4 to 2

    Move E from 3 to 2

    Move H from 3 to 1

    Move G from 4 to 2

    Move K from 3 to 2

    Move D from 4 to 3

    Move H from 1 to 3', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.044}
initial:
- [A, J, C]
- [E, H, I, K]
- [F, B]
- [D, G]
goal:
- [F, I, J]
- [A, B, C, E, G, K]
- [D, H]
