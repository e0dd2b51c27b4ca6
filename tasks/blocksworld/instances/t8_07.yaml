task: blocksworld
id: t8_07
tier: 8
seed: 820258
reference: {answer: 'Move D from 1 to 3

    Move F from 1 to 3

    Move A from 2 to 3

    Move G from 2 to 3

    Move B from 2 to 4

    Move C from 2 to 1

    Move G from 3 to 1

    Move E from 2 to 1

    Move A from 3 to 2

    Move B from 4 to 2

    Move E from 1 to 2

    Move H from 4 to 2', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [F, D]
- [E, C, B, G, A]
- []
- [H]
goal:
- [C, G]
- [A, B, E, H]
- [D, F]
