task: blocksworld
id: t14_08
tier: 14
seed: 1420259
reference: {answer: 'Move J from 2 to 1

    Move A from 2 to 1

    Move B from 4 to 2

    Move I from 3 to 4

    Move F from 3 to 1

    Move C from 3 to 4

    Move D from 3 to 2

    Move F from 1 to 2

    Move A from 1 to 3

    Move C from 4 to 3

    Move J from 1 to 4

    Move E from 1 to 3

    Move H from 1 to 2

    Move J from 4 to 2

    Move I from 4 to 1

    Move G from 4 to 3

    Move J from 2 to 3

    Move K from 4 to 2', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.021}
initial:
- [H, E]
- [A, J]
- [D, C, F, I]
- [K, G, B]
goal:
- [I]
- [B, D, F, H, K]
- [A, C, E, G, J]
