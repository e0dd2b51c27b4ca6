task: blocksworld
id: t8_09
tier: 8
seed: 820260
reference: {answer: 'Move G from 2 to 4

    Move F from 2 to 3

    Move E from 2 to 4

    Move A from 2 to 1

    Move F from 3 to 2

    Move D from 3 to 1

    Move E from 4 to 1

    Move G from 4 to 1

    Move H from 4 to 2

    Move B from 4 to 3

    Move G from 1 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.016}
initial:
- []
- [C, A, E, F, G]
- [D]
- [B, H]
goal:
- [A, D, E]
- [C, F, H]
- [B, G]
