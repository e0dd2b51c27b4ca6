task: blocksworld
id: t5_05
tier: 5
seed: 520256
reference: {answer: 'Move C from 1 to 2

    Move B from 3 to 1

    Move C from 2 to 1

    Move G from 3 to 1

    Move E from 3 to 1

    Move A from 2 to 3

    Move D from 2 to 1

    Move A from 3 to 2

    Move F from 3 to 2

    Move D from 1 to 3

    Move E from 1 to 3

    Move G from 1 to 3

    Move F from 2 to 1', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.002}
initial:
- [C]
- [D, A]
- [F, E, G, B]
goal:
- [B, C, F]
- [A]
- [D, E, G]
