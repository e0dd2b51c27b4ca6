task: pddl_hanoi
id: t4_19
tier: 4
seed: 403421
reference: {answer: '(move d1 peg3 d3)

    (move d2 peg2 peg3)

    (move d1 d3 d2)

    (move d3 d4 peg2)

    (move d1 d2 d4)

    (move d2 peg3 d3)

    (move d1 d4 d2)

    (move d4 peg1 peg3)

    (move d1 d2 d4)

    (move d2 d3 peg1)

    (move d1 d4 d2)

    (move d3 peg2 d4)

    (move d1 d2 d3)

    (move d2 peg1 peg2)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.408}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 d4 - disc\n    peg1 peg2\
  \ peg3 - peg)\n  (:init\n    (on d4 peg1)\n    (on d3 d4)\n    (clear d3)\n    (on d2 peg2)\n    (clear\
  \ d2)\n    (on d1 peg3)\n    (clear d1)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n    (smaller\
  \ d1 peg3)\n    (smaller d2 peg1)\n    (smaller d2 peg2)\n    (smaller d2 peg3)\n    (smaller d3 peg1)\n\
  \    (smaller d3 peg2)\n    (smaller d3 peg3)\n    (smaller d4 peg1)\n    (smaller d4 peg2)\n    (smaller\
  \ d4 peg3)\n    (smaller d1 d2)\n    (smaller d1 d3)\n    (smaller d1 d4)\n    (smaller d2 d3)\n   \
  \ (smaller d2 d4)\n    (smaller d3 d4))\n  (:goal (and\n      (on d2 peg2)\n      (on d4 peg3)\n   \
  \   (on d3 d4)\n      (on d1 d3))))\n"
objects: 7
