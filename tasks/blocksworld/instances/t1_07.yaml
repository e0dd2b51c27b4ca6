task: blocksworld
id: t1_07
tier: 1
seed: 120258
reference: {answer: 'Move D from 3 to 2

    Move B from 3 to 1

    Move A from 3 to 2

    Move B from 1 to 3

    Move C from 1 to 3

    Move A from 2 to 1

    Move D from 2 to 3

    Move E from 2 to 3

    Move A from 1 to 2', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [C]
- [E]
- [A, B, D]
goal:
- []
- [A]
- [B, C, D, E]
