task: blocksworld
id: t6_05
tier: 6
seed: 620256
reference: {answer: 'Move D from 1 to 2

    Move E from 3 to 2

    Move F from 1 to 2

    Move G from 3 to 2

    Move A from 1 to 3

    Move C from 4 to 3

    Move G from 2 to 3', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [A, F, D]
- [B]
- [G, E]
- [C]
goal:
- []
- [B, D, E, F]
- [A, C, G]
