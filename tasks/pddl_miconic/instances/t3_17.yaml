task: pddl_miconic
id: t3_17
tier: 3
seed: 303318
reference: {answer: '(board f5 p2)

    (down f5 f2)

    (board f2 p3)

    (depart f2 p2)

    (down f2 f1)

    (depart f1 p3)

    (up f1 f3)

    (board f3 p4)

    (board f3 p1)

    (up f3 f4)

    (depart f4 p1)

    (up f4 f5)

    (depart f5 p4)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.669}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 - passenger\n \
  \   f1 f2 f3 f4 f5 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n   \
  \ (above f1 f5)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n    (above f3 f4)\n    (above\
  \ f3 f5)\n    (above f4 f5)\n    (lift-at f5)\n    (origin p1 f3)\n    (destin p1 f4)\n    (origin p2\
  \ f5)\n    (destin p2 f2)\n    (origin p3 f2)\n    (destin p3 f1)\n    (origin p4 f3)\n    (destin p4\
  \ f5))\n  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4))))\n"
objects: 9
