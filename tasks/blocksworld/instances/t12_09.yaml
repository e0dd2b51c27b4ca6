task: blocksworld
id: t12_09
tier: 12
seed: 1220260
reference: {answer: 'Move C from 1 to 2

    Move A from 3 to 1

    Move H from 3 to 1

    Move E from 4 to 2

    Move J from 3 to 4

    Move F from 3 to 2

    Move G from 3 to 2

    Move H from 1 to 2

    Move A from 1 to 3

    Move D from 1 to 3

    Move I from 1 to 3

    Move J from 4 to 3', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [I, D, C]
- [B]
- [G, F, J, H, A]
- [E]
goal:
- []
- [B, C, E, F, G, H]
- [A, D, I, J]
