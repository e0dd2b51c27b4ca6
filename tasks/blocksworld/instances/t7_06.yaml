task: blocksworld
id: t7_06
tier: 7
seed: 720257
reference: {answer: 'Move B from 3 to 1

    Move D from 3 to 2

    Move F from 3 to 2

    Move B from 1 to 3

    Move F from 2 to 3

    Move H from 1 to 3

    Move G from 1 to 3

    Move D from 2 to 3

    Move A from 1 to 3

    Move E from 2 to 1

    Move C from 2 to 1

    Move A from 3 to 2

    Move C from 1 to 2

    Move D from 3 to 2

    Move G from 3 to 2

    Move H from 3 to 2', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.004}
initial:
- [A, G, H]
- [C, E]
- [F, D, B]
goal:
- [E]
- [A, C, D, G, H]
- [B, F]
