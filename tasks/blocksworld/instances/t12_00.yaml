task: blocksworld
id: t12_00
tier: 12
seed: 1220251
reference: {answer: 'Move H from 1 to 2

    Move G from 4 to 2

    Move I from 1 to 2

    Move A from 4 to 1

    Move C from 4 to 1

    Move F from 3 to 1

    Move I from 2 to 1

    Move J from 4 to 1

    Move E from 3 to 1

    Move B from 4 to 3

    Move G from 2 to 3

    Move H from 2 to 3

    Move E from 1 to 2', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.01}
initial:
- [I, H]
- [D]
- [E, F]
- [B, J, C, A, G]
goal:
- [A, C, F, I, J]
- [D, E]
- [B, G, H]
