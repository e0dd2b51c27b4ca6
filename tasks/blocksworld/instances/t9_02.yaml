task: blocksworld
id: t9_02
tier: 9
seed: 920253
reference: {answer: 'Move G from 1 to 3

    Move B from 2 to 1

    Move I from 2 to 3

    Move H from 2 to 3

    Move C from 2 to 3

    Move E from 2 to 3

    Move B from 1 to 3

    Move A from 1 to 2

    Move B from 3 to 2

    Move D from 1 to 2

    Move F from 1 to 2

    Move E from 3 to 2

    Move C from 3 to 1

    Move H from 3 to 1

    Move I from 3 to 1

    Move G from 3 to 1

    Move E from 2 to 3

    Move F from 2 to 3

    Move G from 1 to 2

    Move I from 1 to 3', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.143}
initial:
- [F, D, A, G]
- [E, C, H, I, B]
- []
goal:
- [C, H]
- [A, B, D, G]
- [E, F, I]
