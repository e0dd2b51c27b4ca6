task: blocksworld
id: t6_08
tier: 6
seed: 620259
reference: {answer: 'Move E from 1 to 2

    Move D from 4 to 1

    Move E from 2 to 1

    Move A from 2 to 4

    Move G from 3 to 1

    Move F from 2 to 1

    Move B from 3 to 2

    Move A from 4 to 3

    Move C from 4 to 2

    Move F from 1 to 2', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [E]
- [F, A]
- [B, G]
- [C, D]
goal:
- [D, E, G]
- [B, C, F]
- [A]
