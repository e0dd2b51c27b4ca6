task: blocksworld
id: t13_05
tier: 13
seed: 1320256
reference: {answer: 'Move E from 3 to 1

    Move A from 2 to 1

    Move D from 3 to 2

    Move B from 3 to 2

    Move F from 3 to 2

    Move H from 3 to 2

    Move A from 1 to 3

    Move E from 1 to 3

    Move H from 2 to 3

    Move J from 1 to 3

    Move G from 1 to 3

    Move K from 1 to 3

    Move F from 2 to 3

    Move B from 2 to 1

    Move D from 2 to 3

    Move C from 2 to 1

    Move I from 2 to 1

    Move D from 3 to 2

    Move F from 3 to 2

    Move K from 3 to 1

    Move G from 3 to 2', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.018}
initial:
- [K, G, J]
- [I, C, A]
- [H, F, B, D, E]
goal:
- [B, C, I, K]
- [D, F, G]
- [A, E, H, J]
