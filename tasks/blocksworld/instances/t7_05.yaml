task: blocksworld
id: t7_05
tier: 7
seed: 720256
reference: {answer: 'Move D from 2 to 3

    Move G from 1 to 2

    Move B from 1 to 3

    Move F from 1 to 3

    Move H from 1 to 3

    Move G from 2 to 3

    Move A from 1 to 2

    Move C from 1 to 2

    Move G from 3 to 1

    Move H from 3 to 1

    Move F from 3 to 1

    Move C from 2 to 1

    Move B from 3 to 2

    Move C from 1 to 2

    Move D from 3 to 2

    Move E from 3 to 2

    Move F from 1 to 3', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.034}
initial:
- [C, A, H, F, B, G]
- [D]
- [E]
goal:
- [G, H]
- [A, B, C, D, E]
- [F]
