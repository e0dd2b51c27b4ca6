task: blocksworld
id: t12_08
tier: 12
seed: 1220259
reference: {answer: 'Move F from 2 to 4

    Move D from 1 to 4

    Move E from 2 to 4

    Move A from 3 to 2

    Move B from 3 to 2

    Move J from 1 to 3

    Move C from 1 to 2

    Move E from 4 to 1

    Move D from 4 to 2

    Move F from 4 to 2

    Move J from 3 to 2

    Move H from 3 to 1

    Move I from 4 to 1

    Move G from 4 to 3', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [C, J, D]
- [E, F]
- [H, B, A]
- [G, I]
goal:
- [E, H, I]
- [A, B, C, D, F, J]
- [G]
