task: blocksworld
id: t7_09
tier: 7
seed: 720260
reference: {answer: 'Move C from 3 to 2

    Move E from 1 to 2

    Move G from 3 to 2

    Move H from 1 to 2

    Move F from 1 to 2

    Move A from 1 to 3

    Move D from 1 to 2

    Move A from 3 to 1

    Move B from 3 to 1

    Move D from 2 to 1

    Move F from 2 to 3

    Move H from 2 to 1', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [D, A, F, H, E]
- []
- [B, G, C]
goal:
- [A, B, D, H]
- [C, E, G]
- [F]
