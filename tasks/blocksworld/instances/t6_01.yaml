task: blocksworld
id: t6_01
tier: 6
seed: 620252
reference: {answer: 'Move D from 2 to 3

    Move A from 1 to 2

    Move E from 1 to 4

    Move D from 3 to 2

    Move F from 1 to 2

    Move G from 3 to 2

    Move B from 3 to 1

    Move E from 4 to 3

    Move C from 4 to 1', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [F, E, A]
- [D]
- [B, G]
- [C]
goal:
- [B, C]
- [A, D, F, G]
- [E]
