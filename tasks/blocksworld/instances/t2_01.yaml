task: blocksworld
id: t2_01
tier: 2
seed: 220252
reference: {answer: 'Move E from 2 to 4

    Move D from 3 to 4

    Move B from 1 to 3

    Move C from 2 to 3

    Move D from 4 to 3

    Move E from 4 to 3

    Move A from 4 to 1', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [B]
- [C, E]
- [D]
- [A]
goal:
- [A]
- []
- [B, C, D, E]
