task: blocksworld
id: t2_09
tier: 2
seed: 220260
reference: {answer: 'Move D from 2 to 1

    Move B from 3 to 2

    Move A from 4 to 3

    Move D from 1 to 3

    Move E from 1 to 2', cost: 5.0, lower_bound: 5.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [C, E]
- [D]
- [B]
- [A]
goal:
- [C]
- [B, E]
- [A, D]
