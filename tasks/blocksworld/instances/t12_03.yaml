task: blocksworld
id: t12_03
tier: 12
seed: 1220254
reference: {answer: 'Move J from 3 to 4

    Move A from 3 to 2

    Move C from 1 to 2

    Move H from 3 to 2

    Move B from 1 to 4

    Move I from 1 to 2

    Move E from 3 to 1

    Move B from 4 to 3

    Move J from 4 to 2

    Move D from 4 to 3

    Move E from 1 to 3

    Move G from 4 to 3', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.01}
initial:
- [F, I, B, C]
- []
- [E, H, A, J]
- [G, D]
goal:
- [F]
- [A, C, H, I, J]
- [B, D, E, G]
