task: blocksworld
id: t12_01
tier: 12
seed: 1220252
reference: {answer: 'Move A from 4 to 3

    Move I from 2 to 4

    Move H from 2 to 4

    Move D from 1 to 2

    Move G from 1 to 4

    Move J from 1 to 4

    Move A from 3 to 1

    Move E from 3 to 2

    Move F from 3 to 2

    Move C from 3 to 1

    Move J from 4 to 2

    Move G from 4 to 1

    Move H from 4 to 1

    Move I from 4 to 1

    Move B from 4 to 3', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.021}
initial:
- [J, G, D]
- [H, I]
- [C, F, E]
- [B, A]
goal:
- [A, C, G, H, I]
- [D, E, F, J]
- [B]
