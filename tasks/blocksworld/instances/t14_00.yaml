task: blocksworld
id: t14_00
tier: 14
seed: 1420251
reference: {answer: 'Move K from 4 to 1

    Move H from 4 to 2

    Move B from 4 to 2

    Move K from 1 to 4

    Move J from 1 to 4

    Move C from 1 to 4

    Move B from 2 to 1

    Move H from 2 to 4

    Move E from 2 to 1

    Move A from 2 to 4

    Move F from 2 to 1

    Move I from 3 to 1

    Move G from 2 to 3

    Move D from 2 to 1

    Move A from 4 to 2

    Move H from 4 to 3

    Move C from 4 to 2

    Move D from 1 to 2

    Move J from 4 to 3

    Move K from 4 to 1', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.149}
initial:
- [C, J]
- [D, G, F, A, E]
- [I]
- [B, H, K]
goal:
- [B, E, F, I, K]
- [A, C, D]
- [G, H, J]
