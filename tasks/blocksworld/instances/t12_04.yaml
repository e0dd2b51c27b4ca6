task: blocksworld
id: t12_04
tier: 12
seed: 1220255
reference: {answer: 'Move D from 3 to 4

    Move G from 2 to 3

    Move F from 2 to 3

    Move E from 1 to 3

    Move J from 1 to 3

    Move B from 2 to 1

    Move D from 4 to 1

    Move I from 4 to 1

    Move J from 3 to 1

    Move A from 4 to 2

    Move E from 3 to 2

    Move F from 3 to 2

    Move G from 3 to 2', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.014}
initial:
- [J, E]
- [B, F, G]
- [C, H, D]
- [A, I]
goal:
- [B, D, I, J]
- [A, E, F, G]
- [C, H]
