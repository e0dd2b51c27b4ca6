task: blocksworld
id: t10_04
tier: 10
seed: 1020255
reference: {answer: 'Move A from 4 to 3

    Move B from 1 to 4

    Move I from 2 to 1

    Move D from 2 to 1

    Move C from 2 to 3

    Move D from 1 to 3

    Move I from 1 to 3

    Move F from 2 to 1

    Move B from 4 to 2

    Move E from 4 to 2

    Move I from 3 to 2

    Move G from 4 to 3

    Move H from 4 to 1

    Move I from 2 to 1', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.032}
initial:
- [B]
- [F, C, D, I]
- []
- [H, G, E, A]
goal:
- [F, H, I]
- [B, E]
- [A, C, D, G]
