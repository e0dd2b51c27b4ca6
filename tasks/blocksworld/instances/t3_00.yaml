task: blocksworld
id: t3_00
tier: 3
seed: 320251
reference: {answer: 'Move E from 2 to 3

    Move D from 1 to 3

    Move C from 1 to 3

    Move F from 1 to 3

    Move B from 1 to 3

    Move A from 2 to 1

    Move B from 3 to 1

    Move F from 3 to 2

    Move C from 3 to 1

    Move D from 3 to 1

    Move F from 2 to 1', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [B, F, C, D]
- [A, E]
- []
goal:
- [A, B, C, D, F]
- []
- [E]
