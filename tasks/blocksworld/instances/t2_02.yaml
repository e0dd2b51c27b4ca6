task: blocksworld
id: t2_02
tier: 2
seed: 220253
reference: {answer: 'Move C from 2 to 1

    Move A from 3 to 2

    Move B from 4 to 2

    Move C from 1 to 2

    Move D from 3 to 1

    Move E from 4 to 3', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- []
- [C]
- [D, A]
- [E, B]
goal:
- [D]
- [A, B, C]
- [E]
