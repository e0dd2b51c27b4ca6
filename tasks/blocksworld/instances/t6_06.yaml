task: blocksworld
id: t6_06
tier: 6
seed: 620257
reference: {answer: 'Move G from 1 to 4

    Move F from 2 to 4

    Move E from 2 to 4

    Move A from 1 to 2

    Move D from 1 to 4

    Move B from 3 to 2

    Move C from 1 to 3

    Move D from 4 to 3

    Move E from 4 to 3

    Move F from 4 to 1

    Move G from 4 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.016}
initial:
- [C, D, A, G]
- [E, F]
- [B]
- []
goal:
- [F]
- [A, B]
- [C, D, E, G]
