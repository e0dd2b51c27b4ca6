task: blocksworld
id: t9_04
tier: 9
seed: 920255
reference: {answer: 'Move F from 2 to 1

    Move E from 2 to 1

    Move G from 3 to 1

    Move C from 2 to 1

    Move B from 2 to 1

    Move I from 3 to 2

    Move B from 1 to 3

    Move C from 1 to 3

    Move G from 1 to 3

    Move I from 2 to 3

    Move E from 1 to 2

    Move F from 1 to 3

    Move D from 1 to 3

    Move E from 2 to 3

    Move A from 2 to 1

    Move E from 3 to 1

    Move H from 2 to 1

    Move D from 3 to 2

    Move F from 3 to 2', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.068}
initial:
- [D]
- [H, A, B, C, E, F]
- [I, G]
goal:
- [A, E, H]
- [D, F]
- [B, C, G, I]
