task: blocksworld
id: t5_04
tier: 5
seed: 520255
reference: {answer: 'Move E from 2 to 3

    Move C from 2 to 1

    Move E from 3 to 1

    Move A from 2 to 3

    Move E from 1 to 3

    Move F from 2 to 3

    Move C from 1 to 2

    Move D from 1 to 2

    Move F from 3 to 2', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.013}
initial:
- [B, G, D]
- [F, A, C, E]
- []
goal:
- [B, G]
- [C, D, F]
- [A, E]
