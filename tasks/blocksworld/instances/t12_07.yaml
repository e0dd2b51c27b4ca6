task: blocksworld
id: t12_07
tier: 12
seed: 1220258
reference: {answer: 'Move E from 3 to 1

    Move D from 4 to 3

    Move E from 1 to 4

    Move G from 1 to 3

    Move I from 2 to 3

    Move F from 2 to 3

    Move C from 2 to 3

    Move B from 2 to 1

    Move C from 3 to 1

    Move E from 4 to 1

    Move F from 3 to 1

    Move H from 4 to 1

    Move I from 3 to 1

    Move J from 4 to 3

    Move A from 4 to 2', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.025}
initial:
- [G]
- [B, C, F, I]
- [E]
- [A, J, H, D]
goal:
- [B, C, E, F, H, I]
- [A]
- [D, G, J]
