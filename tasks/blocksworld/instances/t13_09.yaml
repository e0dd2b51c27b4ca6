task: blocksworld
id: t13_09
tier: 13
seed: 1320260
reference: {answer: 'Move H from 2 to 1

    Move D from 3 to 2

    Move A from 3 to 2

    Move E from 3 to 1

    Move A from 2 to 3

    Move D from 2 to 1

    Move B from 2 to 3

    Move C from 2 to 3

    Move J from 2 to 3

    Move D from 1 to 2

    Move E from 1 to 2

    Move H from 1 to 2

    Move I from 1 to 2

    Move K from 1 to 2

    Move J from 3 to 2

    Move C from 3 to 2

    Move F from 1 to 3

    Move G from 1 to 3

    Move C from 2 to 1

    Move J from 2 to 3

    Move K from 2 to 1', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.085}
initial:
- [G, F, K, I]
- [J, C, B, H]
- [E, A, D]
goal:
- [C, K]
- [D, E, H, I]
- [A, B, F, G, J]
