task: blocksworld
id: t3_05
tier: 3
seed: 320256
reference: {answer: 'Move A from 3 to 2

    Move F from 1 to 3

    Move B from 1 to 2

    Move F from 3 to 1

    Move E from 3 to 1

    Move C from 3 to 2

    Move E from 1 to 2', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [D, B, F]
- []
- [C, E, A]
goal:
- [D, F]
- [A, B, C, E]
- []
