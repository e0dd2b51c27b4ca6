task: blocksworld
id: t10_03
tier: 10
seed: 1020254
reference: {answer: 'Move G from 1 to 3

    Move F from 1 to 4

    Move E from 1 to 4

    Move D from 2 to 1

    Move G from 3 to 1

    Move I from 2 to 1

    Move C from 3 to 1

    Move E from 4 to 2

    Move F from 4 to 2

    Move H from 3 to 2

    Move A from 4 to 3

    Move B from 4 to 3

    Move C from 1 to 3

    Move I from 1 to 3', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.017}
initial:
- [E, F, G]
- [I, D]
- [H, C]
- [B, A]
goal:
- [D, G]
- [E, F, H]
- [A, B, C, I]
