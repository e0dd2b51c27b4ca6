task: blocksworld
id: t11_09
tier: 11
seed: 1120260
reference: {answer: 'Move G from 2 to 3

    Move B from 2 to 3

    Move E from 1 to 3

    Move A from 2 to 3

    Move J from 1 to 2

    Move H from 1 to 2

    Move A from 3 to 1

    Move E from 3 to 1

    Move H from 2 to 1

    Move J from 2 to 1

    Move C from 2 to 1

    Move B from 3 to 2

    Move C from 1 to 2

    Move G from 3 to 2

    Move F from 3 to 1

    Move I from 3 to 1

    Move G from 2 to 1

    Move D from 3 to 2

    Move G from 1 to 2

    Move I from 1 to 2

    Move F from 1 to 3', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.036}
initial:
- [H, J, E]
- [C, A, B, G]
- [D, I, F]
goal:
- [A, E, H, J]
- [B, C, D, G, I]
- [F]
