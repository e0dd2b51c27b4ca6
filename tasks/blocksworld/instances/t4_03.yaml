task: blocksworld
id: t4_03
tier: 4
seed: 420254
reference: {answer: 'Move A from 2 to 4

    Move F from 1 to 2

    Move D from 3 to 2

    Move C from 3 to 2

    Move A from 4 to 3

    Move E from 1 to 3

    Move B from 4 to 1

    Move C from 2 to 1

    Move D from 2 to 1', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [E, F]
- [A]
- [C, D]
- [B]
goal:
- [B, C, D]
- [F]
- [A, E]
