task: blocksworld
id: t6_00
tier: 6
seed: 620251
reference: {answer: 'Move D from 3 to 1

    Move C from 4 to 1

    Move G from 2 to 1

    Move B from 3 to 2

    Move G from 1 to 2

    Move A from 4 to 3

    Move C from 1 to 3

    Move D from 1 to 3

    Move E from 4 to 1

    Move F from 4 to 3

    Move G from 2 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.015}
initial:
- []
- [G]
- [B, D]
- [F, E, A, C]
goal:
- [E]
- [B]
- [A, C, D, F, G]
