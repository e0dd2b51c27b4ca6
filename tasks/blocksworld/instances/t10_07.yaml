task: blocksworld
id: t10_07
tier: 10
seed: 1020258
reference: {answer: 'Move A from 2 to 1

    Move D from 2 to 1

    Move I from 2 to 4

    Move G from 2 to 4

    Move B from 2 to 3

    Move C from 2 to 3

    Move D from 1 to 3

    Move A from 1 to 2

    Move E from 1 to 3

    Move G from 4 to 1

    Move I from 4 to 2

    Move F from 4 to 3

    Move G from 1 to 3

    Move H from 1 to 3

    Move I from 2 to 3', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.03}
initial:
- [H, E]
- [C, B, G, I, D, A]
- []
- [F]
goal:
- []
- [A]
- [B, C, D, E, F, G, H, I]
