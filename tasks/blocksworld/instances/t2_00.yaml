task: blocksworld
id: t2_00
tier: 2
seed: 220251
reference: {answer: 'Move A from 1 to 3

    Move D from 2 to 3

    Move C from 4 to 1

    Move B from 4 to 2

    Move D from 3 to 2

    Move E from 4 to 1', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [A]
- [D]
- []
- [E, B, C]
goal:
- [C, E]
- [B, D]
- [A]
