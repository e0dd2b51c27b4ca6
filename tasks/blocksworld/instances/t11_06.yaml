task: blocksworld
id: t11_06
tier: 11
seed: 1120257
reference: {answer: 'Move G from 3 to 2

    Move J from 1 to 3

    Move E from 1 to 3

    Move A from 1 to 3

    Move H from 1 to 2

    Move I from 1 to 2

    Move A from 3 to 1

    Move E from 3 to 1

    Move J from 3 to 2

    Move E from 1 to 2

    Move D from 3 to 2

    Move B from 3 to 1

    Move D from 2 to 1

    Move E from 2 to 1', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [I, H, A, E, J]
- [C, F]
- [B, D, G]
goal:
- [A, B, D, E]
- [C, F, G, H, I, J]
- []
