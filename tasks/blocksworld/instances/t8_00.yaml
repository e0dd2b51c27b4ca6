task: blocksworld
id: t8_00
tier: 8
seed: 820251
reference: {answer: 'Move D from 1 to 4

    Move G from 2 to 4

    Move C from 2 to 1

    Move E from 3 to 1

    Move H from 2 to 1

    Move A from 2 to 3

    Move G from 4 to 2

    Move H from 1 to 2

    Move D from 4 to 2

    Move F from 4 to 1

    Move B from 4 to 3

    Move D from 2 to 3', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.025}
initial:
- [D]
- [A, H, C, G]
- [E]
- [B, F]
goal:
- [C, E, F]
- [G, H]
- [A, B, D]
