task: pddl_hanoi
id: t3_15
tier: 3
seed: 303416
reference: {answer: '(move d2 peg4 peg3)

    (move d1 d3 d2)

    (move d3 peg1 peg4)', cost: 3.0, lower_bound: 3.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.463}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 - disc\n    peg1 peg2\
  \ peg3 peg4 - peg)\n  (:init\n    (on d3 peg1)\n    (on d1 d3)\n    (clear d1)\n    (clear peg2)\n \
  \   (clear peg3)\n    (on d2 peg4)\n    (clear d2)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n \
  \   (smaller d1 peg3)\n    (smaller d1 peg4)\n    (smaller d2 peg1)\n    (smaller d2 peg2)\n    (smaller\
  \ d2 peg3)\n    (smaller d2 peg4)\n    (smaller d3 peg1)\n    (smaller d3 peg2)\n    (smaller d3 peg3)\n\
  \    (smaller d3 peg4)\n    (smaller d1 d2)\n    (smaller d1 d3)\n    (smaller d2 d3))\n  (:goal (and\n\
  \      (on d2 peg3)\n      (on d1 d2)\n      (on d3 peg4))))\n"
objects: 7
