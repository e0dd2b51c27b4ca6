task: blocksworld
id: t9_05
tier: 9
seed: 920256
reference: {answer: 'Move F from 1 to 3

    Move H from 1 to 3

    Move A from 2 to 3

    Move B from 1 to 3

    Move D from 2 to 1

    Move B from 3 to 2

    Move A from 3 to 2

    Move H from 3 to 1

    Move F from 3 to 2

    Move I from 3 to 1

    Move G from 3 to 1

    Move F from 2 to 1

    Move C from 3 to 1

    Move E from 3 to 1

    Move A from 2 to 3

    Move B from 2 to 3

    Move E from 1 to 2

    Move C from 1 to 3

    Move F from 1 to 2

    Move G from 1 to 2', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.092}
initial:
- [B, H, F]
- [D, A]
- [E, C, G, I]
goal:
- [D, H, I]
- [E, F, G]
- [A, B, C]
