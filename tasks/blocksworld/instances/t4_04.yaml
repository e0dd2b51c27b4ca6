task: blocksworld
id: t4_04
tier: 4
seed: 420255
reference: {answer: 'Move D from 1 to 2

    Move C from 1 to 2

    Move A from 3 to 2

    Move F from 3 to 1

    Move A from 2 to 3

    Move B from 4 to 3

    Move C from 2 to 3

    Move E from 4 to 2', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.129}
initial:
- [C, D]
- []
- [F, A]
- [E, B]
goal:
- [F]
- [D, E]
- [A, B, C]
