task: blocksworld
id: t13_01
tier: 13
seed: 1320252
reference: {answer: 'Move C from 3 to 2

    Move K from 3 to 1

    Move C from 2 to 3

    Move J from 2 to 1

    Move F from 2 to 1

    Move D from 2 to 3

    Move A from 2 to 3

    Move F from 1 to 2

    Move J from 1 to 2

    Move K from 1 to 2

    Move H from 1 to 2

    Move A from 3 to 2

    Move G from 1 to 2

    Move I from 1 to 2

    Move E from 1 to 3

    Move I from 2 to 1

    Move G from 2 to 3

    Move I from 1 to 3

    Move A from 2 to 1

    Move H from 2 to 1', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.036}
initial:
- [E, I, G, H]
- [A, D, F, J]
- [B, K, C]
goal:
- [A, H]
- [F, J, K]
- [B, C, D, E, G, I]
