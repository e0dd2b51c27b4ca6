task: blocksworld
id: t1_02
tier: 1
seed: 120253
reference: {answer: 'Move A from 1 to 2

    Move B from 1 to 3

    Move A from 2 to 1

    Move B from 3 to 1

    Move E from 3 to 2

    Move D from 3 to 2

    Move C from 3 to 1

    Move D from 2 to 1

    Move E from 2 to 3', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [B, A]
- []
- [C, D, E]
goal:
- [A, B, C, D]
- []
- [E]
