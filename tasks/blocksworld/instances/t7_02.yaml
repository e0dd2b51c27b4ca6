task: blocksworld
id: t7_02
tier: 7
seed: 720253
reference: {answer: 'Move B from 1 to 2

    Move H from 3 to 2

    Move A from 3 to 2

    Move F from 3 to 2

    Move D from 1 to 3

    Move E from 1 to 3

    Move G from 1 to 3

    Move F from 2 to 3

    Move A from 2 to 1

    Move H from 2 to 3

    Move B from 2 to 1

    Move C from 2 to 1

    Move H from 3 to 1

    Move F from 3 to 2

    Move G from 3 to 2', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.007}
initial:
- [G, E, D, B]
- [C]
- [F, A, H]
goal:
- [A, B, C, H]
- [F, G]
- [D, E]
