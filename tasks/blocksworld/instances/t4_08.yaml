task: blocksworld
id: t4_08
tier: 4
seed: 420259
reference: {answer: 'Move F from 1 to 2

    Move B from 3 to 1

    Move C from 3 to 1

    Move F from 2 to 1

    Move A from 4 to 3

    Move D from 2 to 3

    Move F from 1 to 3

    Move E from 4 to 2', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.021}
initial:
- [F]
- [D]
- [C, B]
- [E, A]
goal:
- [B, C]
- [E]
- [A, D, F]
