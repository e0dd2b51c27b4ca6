task: pddl_hanoi
id: t3_13
tier: 3
seed: 303414
reference: {answer: '(move d1 peg2 peg1)

    (move d2 peg3 peg2)

    (move d3 peg4 peg3)

    (move d2 peg2 d3)', cost: 4.0, lower_bound: 4.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.437}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 - disc\n    peg1 peg2\
  \ peg3 peg4 - peg)\n  (:init\n    (clear peg1)\n    (on d1 peg2)\n    (clear d1)\n    (on d2 peg3)\n\
  \    (clear d2)\n    (on d3 peg4)\n    (clear d3)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n  \
  \  (smaller d1 peg3)\n    (smaller d1 peg4)\n    (smaller d2 peg1)\n    (smaller d2 peg2)\n    (smaller\
  \ d2 peg3)\n    (smaller d2 peg4)\n    (smaller d3 peg1)\n    (smaller d3 peg2)\n    (smaller d3 peg3)\n\
  \    (smaller d3 peg4)\n    (smaller d1 d2)\n    (smaller d1 d3)\n    (smaller d2 d3))\n  (:goal (and\n\
  \      (on d1 peg1)\n      (on d3 peg3)\n      (on d2 d3))))\n"
objects: 7
