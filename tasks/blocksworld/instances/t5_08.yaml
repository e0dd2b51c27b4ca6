task: blocksworld
id: t5_08
tier: 5
seed: 520259
reference: {answer: 'Move A from 1 to 3

    Move D from 1 to 3

    Move F from 2 to 3

    Move C from 1 to 3

    Move E from 1 to 2

    Move B from 1 to 2

    Move C from 3 to 1

    Move B from 2 to 3

    Move E from 2 to 1

    Move G from 2 to 1

    Move B from 3 to 2

    Move F from 3 to 2', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [B, E, C, D, A]
- [G, F]
- []
goal:
- [C, E, G]
- [B, F]
- [A, D]
