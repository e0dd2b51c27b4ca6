task: blocksworld
id: t11_04
tier: 11
seed: 1120255
reference: {answer: 'Move F from 2 to 3

    Move B from 1 to 3

    Move C from 2 to 3

    Move D from 1 to 2

    Move J from 1 to 2

    Move C from 3 to 2

    Move B from 3 to 2

    Move A from 1 to 2

    Move F from 3 to 1

    Move I from 3 to 2

    Move H from 3 to 2

    Move G from 3 to 1

    Move H from 2 to 3

    Move I from 2 to 1

    Move H from 3 to 1

    Move E from 3 to 1

    Move A from 2 to 3

    Move B from 2 to 3

    Move C from 2 to 3

    Move J from 2 to 3

    Move E from 1 to 2

    Move H from 1 to 2', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.176}
initial:
- [A, J, D, B]
- [C, F]
- [E, G, H, I]
goal:
- [F, G, I]
- [D, E, H]
- [A, B, C, J]
