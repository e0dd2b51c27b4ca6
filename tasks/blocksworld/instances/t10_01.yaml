task: blocksworld
id: t10_01
tier: 10
seed: 1020252
reference: {answer: 'Move B from 3 to 2

    Move H from 1 to 3

    Move C from 1 to 2

    Move H from 3 to 2

    Move A from 4 to 1

    Move E from 3 to 1

    Move G from 3 to 2

    Move F from 4 to 1

    Move D from 4 to 3

    Move G from 2 to 3

    Move H from 2 to 3

    Move I from 4 to 3', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.014}
initial:
- [C, H]
- []
- [G, E, B]
- [I, D, F, A]
goal:
- [A, E, F]
- [B, C]
- [D, G, H, I]
