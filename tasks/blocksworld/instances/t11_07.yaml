task: blocksworld
id: t11_07
tier: 11
seed: 1120258
reference: {answer: 'Move C from 3 to 1

    Move A from 2 to 1

    Move G from 2 to 1

    Move H from 3 to 1

    Move B from 2 to 3

    Move D from 2 to 3

    Move H from 1 to 3

    Move G from 1 to 3

    Move A from 1 to 2

    Move G from 3 to 2

    Move C from 1 to 2

    Move H from 3 to 2

    Move F from 1 to 3

    Move H from 2 to 3

    Move E from 1 to 2

    Move J from 1 to 2

    Move I from 1 to 3

    Move J from 2 to 3

    Move E from 2 to 3

    Move C from 2 to 1

    Move G from 2 to 1

    Move E from 3 to 2', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.371}
initial:
- [I, J, E, F]
- [D, B, G, A]
- [H, C]
goal:
- [C, G]
- [A, E]
- [B, D, F, H, I, J]
