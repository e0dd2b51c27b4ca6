task: blocksworld
id: t13_06
tier: 13
seed: 1320257
reference: {answer: 'Move J from 1 to 3

    Move B from 2 to 1

    Move G from 2 to 3

    Move E from 2 to 3

    Move B from 1 to 3

    Move A from 1 to 2

    Move B from 3 to 2

    Move D from 1 to 2

    Move E from 3 to 2

    Move G from 3 to 2

    Move J from 3 to 2

    Move K from 3 to 2

    Move F from 3 to 2

    Move C from 3 to 1

    Move H from 3 to 1

    Move I from 3 to 1

    Move F from 2 to 3

    Move K from 2 to 1', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [D, A, J]
- [E, G, B]
- [I, H, C, F, K]
goal:
- [C, H, I, K]
- [A, B, D, E, G, J]
- [F]
