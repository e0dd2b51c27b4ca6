task: blocksworld
id: t11_05
tier: 11
seed: 1120256
reference: {answer: 'Move D from 3 to 2

    Move F from 1 to 2

    Move E from 3 to 2

    Move H from 1 to 3

    Move I from 1 to 3

    Move B from 1 to 3

    Move A from 1 to 3

    Move E from 2 to 1

    Move F from 2 to 1

    Move D from 2 to 3

    Move G from 2 to 1

    Move J from 2 to 1

    Move D from 3 to 1

    Move C from 2 to 1

    Move A from 3 to 1

    Move B from 3 to 2

    Move I from 3 to 2

    Move H from 3 to 2

    Move A from 1 to 3

    Move C from 1 to 3

    Move D from 1 to 3

    Move H from 2 to 3

    Move I from 2 to 3

    Move J from 1 to 3

    Move G from 1 to 2', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 2.722}
initial:
- [A, B, I, H, F]
- [C, J, G]
- [E, D]
goal:
- [E, F]
- [B, G]
- [A, C, D, H, I, J]
