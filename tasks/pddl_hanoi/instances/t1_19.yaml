task: pddl_hanoi
id: t1_19
tier: 1
seed: 103431
reference: {answer: '(move d1 d2 peg2)

    (move d2 peg3 peg1)', cost: 2.0, lower_bound: 2.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.388}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 - disc\n    peg1 peg2 peg3\
  \ - peg)\n  (:init\n    (clear peg1)\n    (clear peg2)\n    (on d2 peg3)\n    (on d1 d2)\n    (clear\
  \ d1)\n    (smaller d1 peg1)\n    (smaller d1 peg2)\n    (smaller d1 peg3)\n    (smaller d2 peg1)\n\
  \    (smaller d2 peg2)\n    (smaller d2 peg3)\n    (smaller d1 d2))\n  (:goal (and\n      (on d2 peg1)\n\
  \      (on d1 peg2))))\n"
objects: 5
