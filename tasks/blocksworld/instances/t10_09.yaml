task: blocksworld
id: t10_09
tier: 10
seed: 1020260
reference: {answer: 'Move H from 4 to 3

    Move D from 4 to 1

    Move E from 4 to 3

    Move C from 4 to 2

    Move D from 1 to 2

    Move F from 1 to 2

    Move A from 1 to 4

    Move E from 3 to 1

    Move H from 3 to 2

    Move G from 3 to 1

    Move A from 4 to 3

    Move I from 4 to 1

    Move B from 4 to 3

    Move H from 2 to 3

    Move I from 1 to 3', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.019}
initial:
- [A, F]
- []
- [G]
- [B, I, C, E, D, H]
goal:
- [E, G]
- [C, D, F]
- [A, B, H, I]
