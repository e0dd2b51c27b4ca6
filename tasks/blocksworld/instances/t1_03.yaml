task: blocksworld
id: t1_03
tier: 1
seed: 120254
reference: {answer: 'Move A from 2 to 3

    Move D from 2 to 1

    Move A from 3 to 2

    Move E from 3 to 2

    Move D from 1 to 2

    Move C from 3 to 1

    Move D from 2 to 3', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.017}
initial:
- [B]
- [D, A]
- [C, E]
goal:
- [B, C]
- [A, E]
- [D]
