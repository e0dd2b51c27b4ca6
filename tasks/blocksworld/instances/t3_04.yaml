task: blocksworld
id: t3_04
tier: 3
seed: 320255
reference: {answer: 'Move E from 1 to 3

    Move D from 1 to 3

    Move A from 2 to 1

    Move B from 2 to 1

    Move D from 3 to 1

    Move E from 3 to 2

    Move F from 3 to 1

    Move E from 2 to 3', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [D, E]
- [B, A]
- [C, F]
goal:
- [A, B, D, F]
- []
- [C, E]
