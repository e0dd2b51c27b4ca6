task: blocksworld
id: t11_03
tier: 11
seed: 1120254
reference: {answer: 'Move I from 2 to 3

    Move H from 1 to 2

    Move I from 3 to 2

    Move G from 3 to 1

    Move J from 3 to 2

    Move G from 1 to 2

    Move D from 1 to 2

    Move A from 3 to 1

    Move D from 2 to 1

    Move G from 2 to 1

    Move C from 3 to 1

    Move E from 3 to 2

    Move C from 1 to 3

    Move E from 2 to 3', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [D, H]
- [F, I]
- [B, E, C, A, J, G]
goal:
- [A, D, G]
- [F, H, I, J]
- [B, C, E]
