task: blocksworld
id: t4_05
tier: 4
seed: 420256
reference: {answer: 'Move B from 3 to 2

    Move D from 1 to 2

    Move A from 4 to 1

    Move C from 3 to 1

    Move E from 3 to 1

    Move D from 2 to 3

    Move E from 1 to 3

    Move F from 4 to 1', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [D]
- []
- [E, C, B]
- [F, A]
goal:
- [A, C, F]
- [B]
- [D, E]
