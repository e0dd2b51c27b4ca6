task: blocksworld
id: t12_02
tier: 12
seed: 1220253
reference: {answer: 'Move E from 2 to 1

    Move D from 4 to 1

    Move B from 4 to 1

    Move J from 3 to 4

    Move I from 2 to 4

    Move F from 2 to 4

    Move B from 1 to 2

    Move D from 1 to 4

    Move E from 1 to 2

    Move G from 3 to 2

    Move H from 1 to 2

    Move C from 1 to 2

    Move A from 1 to 3

    Move C from 2 to 3

    Move D from 4 to 3

    Move F from 4 to 1

    Move I from 4 to 2

    Move J from 4 to 2', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with an admissible bound (misplaced
    blocks, forced second moves, precedence deadlock cycles): no open node below the plan length', proven: true,
  solver: blocksworld_search.astar, seconds: 0.047}
initial:
- [A, C, H]
- [F, I, E]
- [G, J]
- [B, D]
goal:
- [F]
- [B, E, G, H, I, J]
- [A, C, D]
