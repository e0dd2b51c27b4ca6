task: blocksworld
id: t7_07
tier: 7
seed: 720258
reference: {answer: 'Move A from 1 to 3

    Move C from 1 to 2

    Move E from 1 to 2

    Move H from 1 to 2

    Move A from 3 to 1

    Move F from 3 to 1

    Move B from 3 to 2

    Move G from 3 to 1

    Move B from 2 to 3

    Move H from 2 to 1

    Move E from 2 to 1

    Move B from 3 to 1

    Move C from 2 to 3

    Move D from 2 to 3

    Move B from 1 to 2

    Move E from 1 to 2', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.017}
initial:
- [H, E, C, A]
- [D]
- [G, B, F]
goal:
- [A, F, G, H]
- [B, E]
- [C, D]
