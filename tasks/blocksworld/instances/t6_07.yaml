task: blocksworld
id: t6_07
tier: 6
seed: 620258
reference: {answer: 'Move F from 1 to 3

    Move G from 2 to 4

    Move B from 1 to 2

    Move F from 3 to 2

    Move E from 1 to 2

    Move D from 3 to 1

    Move C from 3 to 2

    Move G from 4 to 1

    Move A from 4 to 3

    Move C from 2 to 3

    Move E from 2 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [E, B, F]
- [G]
- [C, D]
- [A]
goal:
- [D, G]
- [B, F]
- [A, C, E]
