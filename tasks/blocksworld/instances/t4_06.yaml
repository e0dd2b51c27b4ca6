task: blocksworld
id: t4_06
tier: 4
seed: 420257
reference: {answer: 'Move B from 2 to 1

    Move D from 2 to 1

    Move C from 2 to 1

    Move A from 3 to 2

    Move E from 3 to 2

    Move C from 1 to 3

    Move E from 2 to 3

    Move D from 1 to 2

    Move F from 4 to 1', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- []
- [C, D, B]
- [E, A]
- [F]
goal:
- [B, F]
- [A, D]
- [C, E]
