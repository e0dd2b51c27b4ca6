task: blocksworld
id: t6_02
tier: 6
seed: 620253
reference: {answer: 'Move A from 1 to 4

    Move E from 3 to 2

    Move C from 3 to 2

    Move B from 3 to 2

    Move G from 3 to 1

    Move A from 4 to 3

    Move B from 2 to 3

    Move C from 2 to 3

    Move D from 4 to 3

    Move E from 2 to 3

    Move F from 4 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [A]
- []
- [G, B, C, E]
- [F, D]
goal:
- [G]
- []
- [A, B, C, D, E, F]
