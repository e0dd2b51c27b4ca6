task: pddl_hanoi
id: t2_16
tier: 2
seed: 203418
reference: {answer: '(move d1 peg1 d2)

    (move d3 peg2 peg1)

    (move d1 d2 peg2)

    (move d2 peg3 d3)

    (move d1 peg2 d2)', cost: 5.0, lower_bound: 5.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.582}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 - disc\n    peg1 peg2\
  \ peg3 - peg)\n  (:init\n    (on d1 peg1)\n    (clear d1)\n    (on d3 peg2)\n    (clear d3)\n    (on\
  \ d2 peg3)\n    (clear d2)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n    (smaller d1 peg3)\n  \
  \  (smaller d2 peg1)\n    (smaller d2 peg2)\n    (smaller d2 peg3)\n    (smaller d3 peg1)\n    (smaller\
  \ d3 peg2)\n    (smaller d3 peg3)\n    (smaller d1 d2)\n    (smaller d1 d3)\n    (smaller d2 d3))\n\
  \  (:goal (and\n      (on d3 peg1)\n      (on d2 d3)\n      (on d1 d2))))\n"
objects: 6
