task: blocksworld
id: t6_09
tier: 6
seed: 620260
reference: {answer: 'Move F from 2 to 3

    Move C from 2 to 3

    Move B from 2 to 1

    Move C from 3 to 1

    Move E from 4 to 2

    Move F from 3 to 2

    Move G from 3 to 2

    Move C from 1 to 3

    Move D from 4 to 1', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [A]
- [B, C, F]
- [G]
- [D, E]
goal:
- [A, B, D]
- [E, F, G]
- [C]
