task: blocksworld
id: t8_04
tier: 8
seed: 820255
reference: {answer: 'Move A from 1 to 2

    Move E from 3 to 4

    Move C from 3 to 2

    Move F from 3 to 2

    Move D from 1 to 3

    Move E from 4 to 3

    Move H from 4 to 3

    Move B from 4 to 1

    Move F from 2 to 1

    Move G from 4 to 1

    Move H from 3 to 1', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [D, A]
- []
- [F, C, E]
- [G, B, H]
goal:
- [B, F, G, H]
- [A, C]
- [D, E]
