task: blocksworld
id: t11_01
tier: 11
seed: 1120252
reference: {answer: 'Move I from 1 to 3

    Move H from 1 to 3

    Move G from 1 to 3

    Move F from 2 to 3

    Move A from 2 to 3

    Move B from 2 to 1

    Move D from 2 to 1

    Move J from 2 to 3

    Move C from 2 to 3

    Move E from 2 to 1

    Move C from 3 to 2

    Move J from 3 to 1

    Move C from 2 to 1

    Move A from 3 to 2

    Move C from 1 to 2

    Move F from 3 to 2

    Move G from 3 to 2

    Move J from 1 to 2

    Move H from 3 to 1', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.14}
initial:
- [G, H, I]
- [E, C, J, D, B, A, F]
- []
goal:
- [B, D, E, H]
- [A, C, F, G, J]
- [I]
