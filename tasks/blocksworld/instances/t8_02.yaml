task: blocksworld
id: t8_02
tier: 8
seed: 820253
reference: {answer: 'Move F from 1 to 4

    Move A from 1 to 2

    Move E from 3 to 1

    Move A from 2 to 3

    Move B from 2 to 3

    Move C from 2 to 3

    Move F from 4 to 2

    Move G from 4 to 2

    Move D from 4 to 3

    Move E from 1 to 3

    Move G from 2 to 3

    Move H from 4 to 3', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [A, F]
- [C, B]
- [E]
- [H, D, G]
goal:
- []
- [F]
- [A, B, C, D, E, G, H]
