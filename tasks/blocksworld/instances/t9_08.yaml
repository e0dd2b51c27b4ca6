task: blocksworld
id: t9_08
tier: 9
seed: 920259
reference: {answer: 'Move D from 2 to 3

    Move I from 2 to 3

    Move C from 2 to 3

    Move A from 1 to 2

    Move C from 3 to 2

    Move I from 3 to 2

    Move F from 1 to 2

    Move D from 3 to 1

    Move E from 3 to 1

    Move F from 2 to 1

    Move B from 3 to 2

    Move H from 3 to 2

    Move G from 3 to 1

    Move H from 2 to 1

    Move B from 2 to 3

    Move H from 1 to 3

    Move I from 2 to 1

    Move H from 3 to 2', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.055}
initial:
- [F, A]
- [C, I, D]
- [G, H, B, E]
goal:
- [D, E, F, G, I]
- [A, C, H]
- [B]
