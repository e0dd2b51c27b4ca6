task: blocksworld
id: t10_00
tier: 10
seed: 1020251
reference: {answer: 'Move I from 2 to 4

    Move E from 2 to 4

    Move F from 2 to 1

    Move D from 3 to 4

    Move G from 3 to 4

    Move B from 2 to 3

    Move F from 1 to 3

    Move A from 1 to 2

    Move G from 4 to 3

    Move D from 4 to 2

    Move E from 4 to 1

    Move I from 4 to 2

    Move E from 1 to 2

    Move H from 4 to 3

    Move C from 4 to 1

    Move E from 2 to 1', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.078}
initial:
- [A]
- [B, F, E, I]
- [G, D]
- [C, H]
goal:
- [C, E]
- [A, D, I]
- [B, F, G, H]
