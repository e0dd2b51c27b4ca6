task: blocksworld
id: t12_06
tier: 12
seed: 1220257
reference: {answer: 'Move D from 1 to 4

    Move J from 1 to 4

    Move I from 3 to 4

    Move F from 1 to 4

    Move B from 3 to 1

    Move G from 2 to 3

    Move A from 2 to 3

    Move C from 2 to 1

    Move A from 3 to 2

    Move F from 4 to 1

    Move G from 3 to 1

    Move H from 3 to 1

    Move I from 4 to 1

    Move J from 4 to 1

    Move D from 4 to 3

    Move E from 4 to 3', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.013}
initial:
- [F, J, D]
- [C, A, G]
- [H, B, I]
- [E]
goal:
- [B, C, F, G, H, I, J]
- [A]
- [D, E]
