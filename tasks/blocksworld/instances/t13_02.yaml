task: blocksworld
id: t13_02
tier: 13
seed: 1320253
reference: {answer: 'Move K from 3 to 1

    Move I from 3 to 1

    Move F from 2 to 3

    Move A from 2 to 3

    Move J from 2 to 3

    Move I from 1 to 3

    Move K from 1 to 3

    Move B from 1 to 2

    Move C from 1 to 2

    Move K from 3 to 1

    Move I from 3 to 2

    Move J from 3 to 2

    Move K from 1 to 2

    Move G from 1 to 2

    Move A from 3 to 1

    Move F from 3 to 2

    Move E from 3 to 2

    Move D from 3 to 1

    Move E from 2 to 1

    Move H from 3 to 1

    Move F from 2 to 3

    Move H from 1 to 3

    Move G from 2 to 1

    Move K from 2 to 1', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.155}
initial:
- [G, C, B]
- [J, A, F]
- [H, D, E, I, K]
goal:
- [A, D, E, G, K]
- [B, C, I, J]
- [F, H]
