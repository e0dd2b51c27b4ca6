task: blocksworld
id: t13_08
tier: 13
seed: 1320259
reference: {answer: 'Move A from 2 to 3

    Move J from 2 to 3

    Move D from 1 to 2

    Move F from 1 to 3

    Move D from 2 to 1

    Move H from 2 to 1

    Move B from 2 to 1

    Move F from 3 to 2

    Move J from 3 to 2

    Move A from 3 to 1

    Move K from 3 to 2

    Move C from 3 to 1

    Move G from 3 to 2

    Move E from 3 to 2

    Move I from 3 to 2

    Move C from 1 to 2

    Move A from 1 to 3

    Move B from 1 to 3

    Move C from 2 to 3

    Move H from 1 to 3

    Move I from 2 to 3

    Move E from 2 to 1

    Move G from 2 to 1

    Move K from 2 to 3

    Move J from 2 to 1', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.601}
initial:
- [F, D]
- [B, H, J, A]
- [I, E, G, C, K]
goal:
- [D, E, G, J]
- [F]
- [A, B, C, H, I, K]
