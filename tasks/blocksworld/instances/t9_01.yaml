task: blocksworld
id: t9_01
tier: 9
seed: 920252
reference: {answer: 'Move D from 2 to 1

    Move A from 2 to 1

    Move H from 3 to 1

    Move F from 3 to 2

    Move G from 3 to 2

    Move H from 1 to 2

    Move A from 1 to 3

    Move D from 1 to 2

    Move I from 1 to 2

    Move B from 1 to 3

    Move I from 2 to 1

    Move D from 2 to 3

    Move H from 2 to 3

    Move I from 1 to 3

    Move G from 2 to 3

    Move F from 2 to 3

    Move E from 1 to 3

    Move C from 2 to 1

    Move E from 3 to 2

    Move F from 3 to 2

    Move G from 3 to 1', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.445}
initial:
- [E, B, I]
- [C, A, D]
- [G, F, H]
goal:
- [C, G]
- [E, F]
- [A, B, D, H, I]
