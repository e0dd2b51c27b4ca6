task: blocksworld
id: t8_01
tier: 8
seed: 820252
reference: {answer: 'Move D from 3 to 2

    Move B from 1 to 3

    Move E from 1 to 3

    Move D from 2 to 1

    Move F from 2 to 1

    Move G from 2 to 3

    Move C from 4 to 2

    Move F from 1 to 2

    Move H from 4 to 2', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [E, B]
- [A, G, F]
- [D]
- [H, C]
goal:
- [D]
- [A, C, F, H]
- [B, E, G]
