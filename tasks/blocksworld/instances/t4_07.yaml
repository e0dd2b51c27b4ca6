task: blocksworld
id: t4_07
tier: 4
seed: 420258
reference: {answer: 'Move A from 1 to 2

    Move C from 3 to 1

    Move D from 4 to 3

    Move A from 2 to 4

    Move F from 2 to 1

    Move E from 2 to 3

    Move A from 4 to 2

    Move B from 4 to 2

    Move F from 1 to 2', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.016}
initial:
- [A]
- [E, F]
- [C]
- [B, D]
goal:
- [C]
- [A, B, F]
- [D, E]
