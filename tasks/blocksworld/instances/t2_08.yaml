task: blocksworld
id: t2_08
tier: 2
seed: 220259
reference: {answer: 'Move E from 2 to 1

    Move B from 3 to 2

    Move E from 1 to 2

    Move A from 4 to 3

    Move C from 4 to 1

    Move D from 4 to 1

    Move E from 2 to 1', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- []
- [E]
- [B]
- [D, C, A]
goal:
- [C, D, E]
- [B]
- [A]
