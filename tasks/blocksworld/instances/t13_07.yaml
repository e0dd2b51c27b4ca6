task: blocksworld
id: t13_07
tier: 13
seed: 1320258
reference: {answer: 'Move E from 1 to 3

    Move C from 1 to 3

    Move B from 1 to 2

    Move C from 3 to 1

    Move E from 3 to 1

    Move J from 3 to 1

    Move K from 3 to 1

    Move B from 2 to 3

    Move I from 2 to 1

    Move F from 2 to 3

    Move D from 2 to 1

    Move G from 2 to 1

    Move H from 2 to 3

    Move G from 1 to 3

    Move D from 1 to 2

    Move G from 3 to 2

    Move I from 1 to 2

    Move K from 1 to 2

    Move J from 1 to 3', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.003}
initial:
- [B, C, E]
- [H, G, D, F, I]
- [A, K, J]
goal:
- [C, E]
- [D, G, I, K]
- [A, B, F, H, J]
