task: blocksworld
id: t5_01
tier: 5
seed: 520252
reference: {answer: 'Move F from 1 to 3

    Move G from 2 to 3

    Move A from 1 to 2

    Move G from 3 to 1

    Move F from 3 to 1

    Move D from 3 to 1

    Move B from 3 to 2

    Move D from 1 to 2

    Move E from 3 to 2

    Move F from 1 to 2

    Move G from 1 to 2

    Move C from 1 to 3

    Move G from 2 to 3', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.014}
initial:
- [C, A, F]
- [G]
- [E, B, D]
goal:
- []
- [A, B, D, E, F]
- [C, G]
