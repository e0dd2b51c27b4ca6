task: blocksworld
id: t14_06
tier: 14
seed: 1420257
reference: {answer: 'Move D from 2 to 1

    Move A from 2 to 4

    Move F from 2 to 4

    Move D from 1 to 2

    Move E from 3 to 2

    Move K from 3 to 2

    Move I from 1 to 2

    Move J from 1 to 2

    Move B from 3 to 1

    Move H from 3 to 2

    Move F from 4 to 2

    Move A from 4 to 3

    Move C from 4 to 1

    Move F from 2 to 1

    Move H from 2 to 1

    Move G from 4 to 3

    Move J from 2 to 3

    Move I from 2 to 1

    Move K from 2 to 1', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.171}
initial:
- [J, I]
- [F, A, D]
- [H, B, K, E]
- [G, C]
goal:
- [B, C, F, H, I, K]
- [D, E]
- [A, G, J]
