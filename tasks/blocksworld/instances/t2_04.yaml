task: blocksworld
id: t2_04
tier: 2
seed: 220255
reference: {answer: 'Move A from 4 to 1

    Move B from 4 to 1

    Move D from 2 to 1

    Move C from 2 to 3

    Move E from 4 to 3', cost: 5.0, lower_bound: 5.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- []
- [C, D]
- []
- [E, B, A]
goal:
- [A, B, D]
- []
- [C, E]
