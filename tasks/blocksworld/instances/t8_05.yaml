task: blocksworld
id: t8_05
tier: 8
seed: 820256
reference: {answer: 'Move H from 2 to 1

    Move A from 3 to 2

    Move B from 3 to 2

    Move H from 1 to 3

    Move D from 1 to 2

    Move E from 4 to 1

    Move H from 3 to 1

    Move C from 3 to 1

    Move F from 4 to 2

    Move G from 3 to 2

    Move C from 1 to 3

    Move H from 1 to 2', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [D]
- [H]
- [G, C, B, A]
- [F, E]
goal:
- [E]
- [A, B, D, F, G, H]
- [C]
