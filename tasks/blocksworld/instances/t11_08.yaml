task: blocksworld
id: t11_08
tier: 11
seed: 1120259
reference: {answer: 'Move D from 3 to 2

    Move C from 3 to 1

    Move J from 3 to 2

    Move C from 1 to 3

    Move A from 1 to 2

    Move E from 1 to 3

    Move G from 1 to 2

    Move F from 1 to 3

    Move G from 2 to 3

    Move A from 2 to 3

    Move J from 2 to 3

    Move D from 2 to 1

    Move H from 2 to 1

    Move I from 2 to 1

    Move J from 3 to 1

    Move A from 3 to 2', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.015}
initial:
- [B, F, G, E, A]
- [I, H]
- [J, C, D]
goal:
- [B, D, H, I, J]
- [A]
- [C, E, F, G]
