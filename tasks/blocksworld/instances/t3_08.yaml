task: blocksworld
id: t3_08
tier: 3
seed: 320259
reference: {answer: 'Move D from 2 to 3

    Move A from 1 to 2

    Move F from 1 to 2

    Move D from 3 to 1

    Move F from 2 to 1

    Move C from 3 to 1

    Move B from 3 to 2

    Move C from 1 to 2

    Move F from 1 to 2

    Move E from 3 to 1

    Move F from 2 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.018}
initial:
- [F, A]
- [D]
- [E, B, C]
goal:
- [D, E]
- [A, B, C]
- [F]
