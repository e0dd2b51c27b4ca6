task: blocksworld
id: t14_05
tier: 14
seed: 1420256
reference: {answer: 'Move H from 2 to 1

    Move F from 3 to 1

    Move G from 2 to 1

    Move C from 3 to 2

    Move D from 4 to 2

    Move E from 3 to 2

    Move G from 1 to 3

    Move F from 1 to 2

    Move H from 1 to 2

    Move J from 1 to 2

    Move K from 1 to 2

    Move I from 1 to 2

    Move A from 4 to 1

    Move G from 3 to 1

    Move B from 4 to 3

    Move I from 2 to 3

    Move K from 2 to 3', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.012}
initial:
- [I, K, J]
- [G, H]
- [E, C, F]
- [B, A, D]
goal:
- [A, G]
- [C, D, E, F, H, J]
- [B, I, K]
