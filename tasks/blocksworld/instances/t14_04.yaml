task: blocksworld
id: t14_04
tier: 14
seed: 1420255
reference: {answer: 'Move J from 1 to 3

    Move A from 1 to 3

    Move D from 2 to 1

    Move C from 2 to 3

    Move K from 2 to 1

    Move G from 4 to 1

    Move F from 2 to 1

    Move B from 4 to 2

    Move C from 3 to 2

    Move A from 3 to 1

    Move J from 3 to 4

    Move I from 3 to 1

    Move E from 3 to 2

    Move H from 3 to 2

    Move I from 1 to 2

    Move A from 1 to 3

    Move F from 1 to 3

    Move G from 1 to 3

    Move J from 4 to 3', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.103}
initial:
- [A, J]
- [F, K, C, D]
- [H, E, I]
- [B, G]
goal:
- [D, K]
- [B, C, E, H, I]
- [A, F, G, J]
