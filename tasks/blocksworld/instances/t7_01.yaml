task: blocksworld
id: t7_01
tier: 7
seed: 720252
reference: {answer: 'Move G from 1 to 3

    Move C from 2 to 3

    Move A from 2 to 1

    Move C from 3 to 1

    Move G from 3 to 2

    Move F from 3 to 2

    Move D from 3 to 1

    Move F from 2 to 1

    Move G from 2 to 1

    Move B from 3 to 2

    Move G from 1 to 2

    Move E from 3 to 1

    Move H from 3 to 2

    Move E from 1 to 3

    Move F from 1 to 3', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.006}
initial:
- [G]
- [A, C]
- [H, E, B, D, F]
goal:
- [A, C, D]
- [B, G, H]
- [E, F]
