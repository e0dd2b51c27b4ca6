task: blocksworld
id: t13_00
tier: 13
seed: 1320251
reference: {answer: 'Move E from 1 to 3

    Move A from 1 to 3

    Move K from 1 to 2

    Move C from 1 to 3

    Move K from 2 to 1

    Move H from 2 to 1

    Move I from 2 to 1

    Move J from 2 to 1

    Move D from 2 to 1

    Move C from 3 to 2

    Move A from 3 to 1

    Move E from 3 to 2

    Move G from 3 to 1

    Move F from 3 to 2

    Move G from 1 to 2

    Move B from 3 to 2

    Move A from 1 to 3

    Move B from 2 to 3

    Move D from 1 to 3

    Move J from 1 to 2

    Move I from 1 to 3

    Move J from 2 to 3

    Move H from 1 to 2

    Move K from 1 to 2', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.07}
initial:
- [C, K, A, E]
- [D, J, I, H]
- [B, F, G]
goal:
- []
- [C, E, F, G, H, K]
- [A, B, D, I, J]
