task: blocksworld
id: t8_08
tier: 8
seed: 820259
reference: {answer: 'Move E from 1 to 4

    Move F from 2 to 3

    Move C from 2 to 4

    Move A from 2 to 1

    Move F from 3 to 1

    Move D from 3 to 2

    Move H from 3 to 1

    Move C from 4 to 1

    Move E from 4 to 2

    Move G from 3 to 2

    Move B from 4 to 3

    Move C from 1 to 3

    Move H from 1 to 3', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.118}
initial:
- [E]
- [A, C, F]
- [G, H, D]
- [B]
goal:
- [A, F]
- [D, E, G]
- [B, C, H]
