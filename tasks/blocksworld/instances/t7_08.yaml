task: blocksworld
id: t7_08
tier: 7
seed: 720259
reference: {answer: 'Move C from 3 to 1

    Move A from 3 to 1

    Move E from 2 to 1

    Move H from 2 to 1

    Move D from 2 to 3

    Move H from 1 to 3

    Move E from 1 to 3

    Move A from 1 to 2

    Move C from 1 to 3

    Move F from 1 to 3

    Move G from 1 to 3

    Move B from 1 to 2

    Move G from 3 to 1

    Move F from 3 to 1

    Move C from 3 to 2

    Move E from 3 to 2

    Move F from 1 to 2

    Move G from 1 to 2

    Move H from 3 to 2', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.058}
initial:
- [B, G, F]
- [D, H, E]
- [A, C]
goal:
- []
- [A, B, C, E, F, G, H]
- [D]
