task: pddl_hanoi
id: t1_08
tier: 1
seed: 103412
reference: {answer: '(move d1 peg3 peg2)

    (move d2 peg1 peg3)

    (move d1 peg2 d2)', cost: 3.0, lower_bound: 3.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.385}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 - disc\n    peg1 peg2 peg3\
  \ - peg)\n  (:init\n    (on d2 peg1)\n    (clear d2)\n    (clear peg2)\n    (on d1 peg3)\n    (clear\
  \ d1)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n    (smaller d1 peg3)\n    (smaller d2 peg1)\n\
  \    (smaller d2 peg2)\n    (smaller d2 peg3)\n    (smaller d1 d2))\n  (:goal (and\n      (on d2 peg3)\n\
  \      (on d1 d2))))\n"
objects: 5
