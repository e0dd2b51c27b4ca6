task: blocksworld
id: t1_05
tier: 1
seed: 120256
reference: {answer: 'Move B from 1 to 2

    Move E from 1 to 2

    Move A from 3 to 1

    Move E from 2 to 1

    Move C from 3 to 1

    Move B from 2 to 3

    Move C from 1 to 3

    Move D from 2 to 3', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [E, B]
- [D]
- [C, A]
goal:
- [A, E]
- []
- [B, C, D]
