task: blocksworld
id: t13_03
tier: 13
seed: 1320254
reference: {answer: 'Move G from 1 to 2

    Move D from 3 to 2

    Move C from 1 to 2

    Move I from 1 to 3

    Move A from 1 to 2

    Move F from 1 to 2

    Move I from 3 to 1

    Move J from 3 to 2

    Move K from 3 to 1

    Move J from 2 to 1

    Move H from 3 to 1

    Move F from 2 to 1

    Move A from 2 to 3

    Move C from 2 to 3

    Move D from 2 to 3

    Move G from 2 to 1

    Move B from 2 to 1

    Move E from 2 to 3

    Move B from 1 to 2

    Move G from 1 to 3

    Move F from 1 to 2

    Move G from 3 to 2

    Move H from 1 to 2

    Move J from 1 to 2', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.473}
initial:
- [F, A, I, C, G]
- [E, B]
- [H, K, J, D]
goal:
- [I, K]
- [B, F, G, H, J]
- [A, C, D, E]
