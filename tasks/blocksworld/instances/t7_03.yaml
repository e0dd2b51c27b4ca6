task: blocksworld
id: t7_03
tier: 7
seed: 720254
reference: {answer: 'Move H from 3 to 2

    Move A from 1 to 3

    Move B from 1 to 2

    Move C from 1 to 3

    Move E from 1 to 3

    Move B from 2 to 3

    Move H from 2 to 1

    Move B from 3 to 1

    Move E from 3 to 1

    Move D from 2 to 3

    Move E from 1 to 3

    Move F from 2 to 1

    Move G from 2 to 3

    Move F from 1 to 3

    Move B from 1 to 2

    Move H from 1 to 2

    Move F from 3 to 1', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.273}
initial:
- [E, C, B, A]
- [G, F, D]
- [H]
goal:
- [F]
- [B, H]
- [A, C, D, E, G]
