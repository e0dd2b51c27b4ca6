task: blocksworld
id: t12_05
tier: 12
seed: 1220256
reference: {answer: 'Move G from 2 to 4

    Move D from 3 to 2

    Move A from 3 to 4

    Move I from 3 to 2

    Move J from 3 to 2

    Move F from 1 to 2

    Move C from 1 to 2

    Move B from 1 to 3

    Move C from 2 to 3

    Move A from 4 to 1

    Move G from 4 to 3

    Move H from 4 to 3

    Move E from 4 to 1

    Move F from 2 to 1

    Move H from 3 to 1

    Move J from 2 to 1', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.015}
initial:
- [B, C, F]
- [G]
- [J, I, A, D]
- [E, H]
goal:
- [A, E, F, H, J]
- [D, I]
- [B, C, G]
