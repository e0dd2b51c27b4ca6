task: blocksworld
id: t10_08
tier: 10
seed: 1020259
reference: {answer: 'Move E from 2 to 4

    Move D from 1 to 4

    Move A from 2 to 1

    Move G from 3 to 2

    Move B from 3 to 1

    Move G from 2 to 1

    Move C from 3 to 2

    Move H from 3 to 1

    Move F from 3 to 1

    Move D from 4 to 3

    Move E from 4 to 3

    Move F from 1 to 3

    Move I from 4 to 2', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.016}
initial:
- [D]
- [A, E]
- [F, H, C, B, G]
- [I]
goal:
- [A, B, G, H]
- [C, I]
- [D, E, F]
