task: blocksworld
id: t5_03
tier: 5
seed: 520254
reference: {answer: 'Move B from 1 to 2

    Move E from 1 to 3

    Move A from 1 to 3

    Move B from 2 to 1

    Move F from 2 to 1

    Move A from 3 to 2

    Move E from 3 to 2

    Move G from 3 to 2

    Move F from 1 to 2

    Move D from 3 to 1

    Move F from 2 to 1

    Move G from 2 to 1', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [A, E, B]
- [F]
- [C, D, G]
goal:
- [B, D, F, G]
- [A, E]
- [C]
