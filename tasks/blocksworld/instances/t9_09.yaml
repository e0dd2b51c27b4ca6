task: blocksworld
id: t9_09
tier: 9
seed: 920260
reference: {answer: 'Move A from 2 to 3

    Move I from 2 to 3

    Move H from 1 to 3

    Move B from 2 to 1

    Move G from 2 to 3

    Move B from 1 to 2

    Move E from 1 to 2

    Move G from 3 to 2

    Move H from 3 to 2

    Move I from 3 to 2

    Move A from 3 to 2

    Move C from 3 to 1

    Move F from 3 to 1

    Move D from 3 to 1

    Move A from 2 to 3

    Move D from 1 to 3

    Move F from 1 to 3', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [E, H]
- [G, B, I, A]
- [D, F, C]
goal:
- [C]
- [B, E, G, H, I]
- [A, D, F]
