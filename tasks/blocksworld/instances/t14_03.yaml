task: blocksworld
id: t14_03
tier: 14
seed: 1420254
reference: {answer: 'Move B from 3 to 1

    Move H from 3 to 4

    Move I from 3 to 4

    Move A from 2 to 3

    Move B from 1 to 3

    Move G from 1 to 4

    Move F from 1 to 4

    Move D from 2 to 3

    Move E from 2 to 3

    Move J from 1 to 3

    Move C from 1 to 2

    Move K from 1 to 2

    Move F from 4 to 1

    Move J from 3 to 1

    Move K from 2 to 1

    Move G from 4 to 2

    Move I from 4 to 3

    Move H from 4 to 2', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.01}
initial:
- [K, C, J, F, G]
- [E, D, A]
- [I, H, B]
- []
goal:
- [F, J, K]
- [C, G, H]
- [A, B, D, E, I]
