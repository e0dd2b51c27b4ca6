task: blocksworld
id: t5_02
tier: 5
seed: 520253
reference: {answer: 'Move G from 1 to 2

    Move E from 1 to 2

    Move B from 3 to 2

    Move C from 3 to 2

    Move A from 3 to 1

    Move C from 2 to 3

    Move B from 2 to 1

    Move C from 3 to 1

    Move E from 2 to 1

    Move G from 2 to 1

    Move D from 2 to 3

    Move G from 1 to 3

    Move F from 2 to 1', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.014}
initial:
- [E, G]
- [F, D]
- [A, C, B]
goal:
- [A, B, C, E, F]
- []
- [D, G]
