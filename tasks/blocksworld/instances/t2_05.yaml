task: blocksworld
id: t2_05
tier: 2
seed: 220256
reference: {answer: 'Move B from 2 to 4

    Move C from 2 to 1

    Move E from 2 to 3

    Move C from 1 to 3

    Move A from 2 to 1

    Move B from 4 to 2

    Move C from 3 to 2

    Move D from 4 to 1', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- []
- [A, E, C, B]
- []
- [D]
goal:
- [A, D]
- [B, C]
- [E]
