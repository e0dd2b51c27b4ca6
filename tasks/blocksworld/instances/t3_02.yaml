task: blocksworld
id: t3_02
tier: 3
seed: 320253
reference: {answer: 'Move A from 3 to 2

    Move E from 1 to 3

    Move A from 2 to 3

    Move D from 1 to 3

    Move B from 2 to 1

    Move D from 3 to 1

    Move F from 2 to 1

    Move A from 3 to 2

    Move F from 1 to 3', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.013}
initial:
- [D, E]
- [F, B]
- [C, A]
goal:
- [B, D]
- [A]
- [C, E, F]
