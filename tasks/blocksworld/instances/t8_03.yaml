task: blocksworld
id: t8_03
tier: 8
seed: 820254
reference: {answer: 'Move B from 3 to 4

    Move C from 3 to 2

    Move F from 3 to 4

    Move D from 3 to 2

    Move E from 1 to 2

    Move A from 1 to 3

    Move H from 1 to 2

    Move F from 4 to 1

    Move B from 4 to 3

    Move G from 4 to 3', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.013}
initial:
- [H, A, E]
- []
- [D, F, C, B]
- [G]
goal:
- [F]
- [C, D, E, H]
- [A, B, G]
