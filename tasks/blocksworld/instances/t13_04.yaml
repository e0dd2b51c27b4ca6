task: blocksworld
id: t13_04
tier: 13
seed: 1320255
reference: {answer: 'Move E from 2 to 3

    Move B from 2 to 1

    Move D from 2 to 3

    Move B from 1 to 2

    Move H from 1 to 3

    Move I from 1 to 3

    Move A from 1 to 3

    Move F from 1 to 2

    Move K from 1 to 2

    Move A from 3 to 1

    Move I from 3 to 1

    Move H from 3 to 2

    Move D from 3 to 2

    Move I from 1 to 2

    Move E from 3 to 1

    Move G from 3 to 1

    Move I from 2 to 1

    Move J from 3 to 1

    Move D from 2 to 3

    Move H from 2 to 3', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.094}
initial:
- [K, F, A, I, H]
- [D, B, E]
- [C, J, G]
goal:
- [A, E, G, I, J]
- [B, F, K]
- [C, D, H]
