task: blocksworld
id: t9_07
tier: 9
seed: 920258
reference: {answer: 'Move H from 2 to 1

    Move C from 3 to 1

    Move B from 2 to 3

    Move E from 2 to 3

    Move A from 2 to 3

    Move G from 2 to 3

    Move C from 1 to 2

    Move H from 1 to 3

    Move F from 1 to 2

    Move I from 1 to 2

    Move H from 3 to 2

    Move G from 3 to 2

    Move A from 3 to 1

    Move E from 3 to 2

    Move B from 3 to 1

    Move D from 3 to 1

    Move E from 2 to 1

    Move G from 2 to 1

    Move H from 2 to 1', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.077}
initial:
- [I, F]
- [G, A, E, B, H]
- [D, C]
goal:
- [A, B, D, E, G, H]
- [C, F, I]
- []
