task: blocksworld
id: t3_07
tier: 3
seed: 320258
reference: {answer: 'Move D from 1 to 2

    Move E from 3 to 2

    Move B from 3 to 1

    Move F from 3 to 2

    Move C from 3 to 1

    Move F from 2 to 3

    Move E from 2 to 1', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [A, D]
- []
- [C, F, B, E]
goal:
- [A, B, C, E]
- [D]
- [F]
