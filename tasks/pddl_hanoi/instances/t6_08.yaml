task: pddl_hanoi
id: t6_08
tier: 6
seed: 603409
reference: {answer: '(move d1 d2 d3)

    (move d2 d4 peg3)

    (move d1 d3 d2)

    (move d3 d5 d4)

    (move d1 d2 d5)

    (move d2 peg3 d3)

    (move d1 d5 d2)

    (move d5 peg1 peg3)

    (move d1 d2 d5)

    (move d2 d3 peg1)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.5}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 d4 d5 - disc\n    peg1\
  \ peg2 peg3 - peg)\n  (:init\n    (on d5 peg1)\n    (on d3 d5)\n    (clear d3)\n    (on d4 peg2)\n \
  \   (on d2 d4)\n    (on d1 d2)\n    (clear d1)\n    (clear peg3)\n    (smaller d1 peg1)\n    (smaller\
  \ d1 peg2)\n    (smaller d1 peg3)\n    (smaller d2 peg1)\n    (smaller d2 peg2)\n    (smaller d2 peg3)\n\
  \    (smaller d3 peg1)\n    (smaller d3 peg2)\n    (smaller d3 peg3)\n    (smaller d4 peg1)\n    (smaller\
  \ d4 peg2)\n    (smaller d4 peg3)\n    (smaller d5 peg1)\n    (smaller d5 peg2)\n    (smaller d5 peg3)\n\
  \    (smaller d1 d2)\n    (smaller d1 d3)\n    (smaller d1 d4)\n    (smaller d1 d5)\n    (smaller d2\
  \ d3)\n    (smaller d2 d4)\n    (smaller d2 d5)\n    (smaller d3 d4)\n    (smaller d3 d5)\n    (smaller\
  \ d4 d5))\n  (:goal (and\n      (on d2 peg1)\n      (on d4 peg2)\n      (on d3 d4)\n      (on d5 peg3)\n\
  \      (on d1 d5))))\n"
objects: 8
