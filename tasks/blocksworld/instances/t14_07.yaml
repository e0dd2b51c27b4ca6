task: blocksworld
id: t14_07
tier: 14
seed: 1420258
reference: {answer: 'Move J from 1 to 2

    Move H from 1 to 2

    Move B from 1 to 2

    Move A from 4 to 1

    Move B from 2 to 1

    Move K from 3 to 4

    Move C from 3 to 4

    Move G from 3 to 1

    Move H from 2 to 3

    Move J from 2 to 3

    Move E from 2 to 3

    Move I from 2 to 1

    Move C from 4 to 2

    Move E from 3 to 2

    Move K from 4 to 1

    Move F from 4 to 2

    Move K from 1 to 2', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.011}
initial:
- [B, H, J]
- [I, E]
- [D, G, C, K]
- [F, A]
goal:
- [A, B, G, I]
- [C, E, F, K]
- [D, H, J]
