task: blocksworld
id: t11_00
tier: 11
seed: 1120251
reference: {answer: 'Move A from 3 to 2

    Move J from 1 to 3

    Move E from 1 to 3

    Move B from 1 to 3

    Move A from 2 to 1

    Move B from 3 to 1

    Move I from 2 to 1

    Move G from 2 to 1

    Move E from 3 to 2

    Move J from 3 to 1

    Move F from 3 to 1

    Move E from 2 to 1

    Move D from 3 to 1

    Move C from 2 to 3

    Move H from 2 to 3

    Move D from 1 to 2

    Move E from 1 to 2

    Move F from 1 to 2

    Move J from 1 to 3

    Move G from 1 to 2', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.041}
initial:
- [B, E, J]
- [H, C, G, I]
- [D, F, A]
goal:
- [A, B, I]
- [D, E, F, G]
- [C, H, J]
