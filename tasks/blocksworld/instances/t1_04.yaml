task: blocksworld
id: t1_04
tier: 1
seed: 120255
reference: {answer: 'Move A from 1 to 2

    Move C from 3 to 1

    Move A from 2 to 3

    Move B from 2 to 3

    Move C from 1 to 3

    Move D from 2 to 1

    Move E from 2 to 1', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [A]
- [E, D, B]
- [C]
goal:
- [D, E]
- []
- [A, B, C]
