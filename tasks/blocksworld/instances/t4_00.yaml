task: blocksworld
id: t4_00
tier: 4
seed: 420251
reference: {answer: 'Move C from 3 to 4

    Move E from 3 to 2

    Move D from 3 to 1

    Move E from 2 to 1

    Move A from 2 to 3

    Move F from 2 to 1

    Move C from 4 to 2', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.017}
initial:
- [B]
- [F, A]
- [D, E, C]
- []
goal:
- [B, D, E, F]
- [C]
- [A]
