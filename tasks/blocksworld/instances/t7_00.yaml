task: blocksworld
id: t7_00
tier: 7
seed: 720251
reference: {answer: 'Move F from 2 to 1

    Move E from 3 to 1

    Move A from 2 to 3

    Move B from 2 to 1

    Move A from 3 to 1

    Move G from 2 to 3

    Move C from 2 to 1

    Move D from 2 to 3

    Move C from 1 to 3

    Move A from 1 to 2

    Move B from 1 to 2

    Move C from 3 to 2

    Move E from 1 to 2

    Move F from 1 to 2

    Move D from 3 to 1

    Move G from 3 to 2

    Move H from 3 to 2

    Move D from 1 to 3', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.095}
initial:
- []
- [D, C, G, B, A, F]
- [H, E]
goal:
- []
- [A, B, C, E, F, G, H]
- [D]
