task: blocksworld
id: t14_09
tier: 14
seed: 1420260
reference: {answer: 'Move E from 2 to 1

    Move D from 2 to 1

    Move B from 4 to 2

    Move D from 1 to 2

    Move E from 1 to 2

    Move H from 3 to 2

    Move G from 3 to 2

    Move J from 3 to 2

    Move A from 3 to 1

    Move F from 4 to 1

    Move K from 4 to 1

    Move J from 2 to 1

    Move C from 4 to 3

    Move G from 2 to 3

    Move I from 4 to 2

    Move J from 1 to 2', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.007}
initial:
- []
- [D, E]
- [A, J, G, H]
- [I, C, K, F, B]
goal:
- [A, F, K]
- [B, D, E, H, I, J]
- [C, G]
