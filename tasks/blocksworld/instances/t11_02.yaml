task: blocksworld
id: t11_02
tier: 11
seed: 1120253
reference: {answer: 'Move B from 1 to 2

    Move A from 3 to 1

    Move B from 2 to 3

    Move F from 2 to 3

    Move H from 2 to 1

    Move F from 3 to 1

    Move E from 2 to 1

    Move G from 2 to 1

    Move B from 3 to 2

    Move D from 3 to 2

    Move G from 1 to 3

    Move E from 1 to 2

    Move F from 1 to 2

    Move H from 1 to 2

    Move G from 3 to 2

    Move I from 3 to 2

    Move C from 3 to 1

    Move I from 2 to 1

    Move J from 3 to 1

    Move G from 2 to 3

    Move J from 1 to 3', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.235}
initial:
- [B]
- [G, E, H, F]
- [J, C, I, D, A]
goal:
- [A, C, I]
- [B, D, E, F, H]
- [G, J]
