task: blocksworld
id: t3_09
tier: 3
seed: 320260
reference: {answer: 'Move A from 2 to 1

    Move E from 2 to 3

    Move B from 2 to 3

    Move A from 1 to 2

    Move B from 3 to 2

    Move D from 1 to 3

    Move C from 1 to 3

    Move F from 1 to 2

    Move C from 3 to 1

    Move D from 3 to 1', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [F, C, D]
- [B, E, A]
- []
goal:
- [C, D]
- [A, B, F]
- [E]
