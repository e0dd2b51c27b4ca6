task: blocksworld
id: t10_06
tier: 10
seed: 1020257
reference: {answer: 'Move I from 1 to 2

    Move F from 3 to 1

    Move G from 3 to 1

    Move H from 3 to 1

    Move B from 3 to 1

    Move A from 4 to 3

    Move B from 1 to 3

    Move D from 4 to 1

    Move C from 4 to 3

    Move D from 1 to 3

    Move H from 1 to 3', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.001}
initial:
- [I]
- [E]
- [B, H, G, F]
- [C, D, A]
goal:
- [F, G]
- [E, I]
- [A, B, C, D, H]
