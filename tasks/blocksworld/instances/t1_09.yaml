task: blocksworld
id: t1_09
tier: 1
seed: 120260
reference: {answer: 'Move B from 2 to 3

    Move E from 2 to 1

    Move B from 3 to 1

    Move D from 3 to 2

    Move C from 3 to 2

    Move B from 1 to 3

    Move C from 2 to 3', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.0}
initial:
- [A]
- [E, B]
- [C, D]
goal:
- [A, E]
- [D]
- [B, C]
