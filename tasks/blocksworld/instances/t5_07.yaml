task: blocksworld
id: t5_07
tier: 5
seed: 520258
reference: {answer: 'Move G from 1 to 3

    Move C from 1 to 2

    Move G from 3 to 1

    Move F from 3 to 1

    Move C from 2 to 3

    Move D from 2 to 3

    Move F from 1 to 3

    Move G from 1 to 3

    Move E from 2 to 3

    Move A from 1 to 2

    Move B from 1 to 2

    Move E from 3 to 1', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [B, A, C, G]
- [E, D]
- [F]
goal:
- [E]
- [A, B]
- [C, D, F, G]
