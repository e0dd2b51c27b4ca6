task: blocksworld
id: t9_03
tier: 9
seed: 920254
reference: {answer: 'Move I from 3 to 2

    Move F from 3 to 2

    Move B from 3 to 2

    Move G from 1 to 2

    Move D from 1 to 2

    Move C from 3 to 1

    Move A from 3 to 2

    Move E from 3 to 1

    Move A from 2 to 3

    Move D from 2 to 3

    Move G from 2 to 3

    Move B from 2 to 3

    Move F from 2 to 1

    Move I from 2 to 1

    Move H from 2 to 1

    Move B from 3 to 2

    Move G from 3 to 2

    Move H from 1 to 2

    Move I from 1 to 3', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.083}
initial:
- [D, G]
- [H]
- [E, A, C, B, F, I]
goal:
- [C, E, F]
- [B, G, H]
- [A, D, I]
