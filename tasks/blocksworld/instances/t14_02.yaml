task: blocksworld
id: t14_02
tier: 14
seed: 1420253
reference: {answer: 'Move K from 2 to 4

    Move J from 2 to 4

    Move C from 3 to 2

    Move G from 1 to 2

    Move A from 1 to 3

    Move H from 1 to 2

    Move E from 1 to 2

    Move A from 3 to 1

    Move B from 3 to 1

    Move E from 2 to 1

    Move J from 4 to 3

    Move K from 4 to 3

    Move I from 4 to 3

    Move H from 2 to 3

    Move F from 4 to 1

    Move G from 2 to 1

    Move D from 4 to 2

    Move H from 3 to 2

    Move I from 3 to 2

    Move K from 3 to 2', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.081}
initial:
- [E, H, A, G]
- [J, K]
- [B, C]
- [D, F, I]
goal:
- [A, B, E, F, G]
- [C, D, H, I, K]
- [J]
