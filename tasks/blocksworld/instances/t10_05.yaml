task: blocksworld
id: t10_05
tier: 10
seed: 1020256
reference: {answer: 'Move E from 2 to 3

    Move F from 1 to 4

    Move D from 1 to 3

    Move B from 1 to 2

    Move D from 3 to 2

    Move E from 3 to 2

    Move A from 3 to 1

    Move H from 3 to 2

    Move A from 1 to 3

    Move G from 1 to 3

    Move I from 1 to 2

    Move G from 3 to 2

    Move F from 4 to 1

    Move C from 4 to 3

    Move G from 2 to 3', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.108}
initial:
- [I, G, B, D, F]
- [E]
- [H, A]
- [C]
goal:
- [F]
- [B, D, E, H, I]
- [A, C, G]
