task: blocksworld
id: t5_00
tier: 5
seed: 520251
reference: {answer: 'Move D from 1 to 3

    Move A from 1 to 3

    Move G from 1 to 3

    Move C from 2 to 3

    Move B from 1 to 2

    Move C from 3 to 2

    Move G from 3 to 2

    Move A from 3 to 1

    Move D from 3 to 1

    Move G from 2 to 1

    Move F from 3 to 1

    Move E from 3 to 2

    Move F from 1 to 3

    Move G from 1 to 2', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [B, G, A, D]
- [C]
- [E, F]
goal:
- [A, D]
- [B, C, E, G]
- [F]
