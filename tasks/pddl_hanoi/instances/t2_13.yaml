task: pddl_hanoi
id: t2_13
tier: 2
seed: 203415
reference: {answer: '(move d2 peg2 peg3)

    (move d1 d3 d2)

    (move d3 peg1 peg2)

    (move d1 d2 d3)

    (move d2 peg3 peg1)

    (move d1 d3 peg3)', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.368}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 - disc\n    peg1 peg2\
  \ peg3 - peg)\n  (:init\n    (on d3 peg1)\n    (on d1 d3)\n    (clear d1)\n    (on d2 peg2)\n    (clear\
  \ d2)\n    (clear peg3)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n    (smaller d1 peg3)\n    (smaller\
  \ d2 peg1)\n    (smaller d2 peg2)\n    (smaller d2 peg3)\n    (smaller d3 peg1)\n    (smaller d3 peg2)\n\
  \    (smaller d3 peg3)\n    (smaller d1 d2)\n    (smaller d1 d3)\n    (smaller d2 d3))\n  (:goal (and\n\
  \      (on d2 peg1)\n      (on d3 peg2)\n      (on d1 peg3))))\n"
objects: 6
