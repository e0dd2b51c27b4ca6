task: blocksworld
id: t10_02
tier: 10
seed: 1020253
reference: {answer: 'Move B from 1 to 2

    Move D from 4 to 2

    Move E from 1 to 2

    Move G from 1 to 2

    Move I from 1 to 2

    Move A from 4 to 1

    Move I from 2 to 4

    Move C from 3 to 1

    Move G from 2 to 1

    Move H from 3 to 1

    Move E from 2 to 3

    Move H from 1 to 3

    Move I from 4 to 1

    Move F from 4 to 2', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.018}
initial:
- [I, G, E, B]
- []
- [H, C]
- [F, A, D]
goal:
- [A, C, G, I]
- [B, D, F]
- [E, H]
