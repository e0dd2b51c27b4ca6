task: pddl_miconic
id: t4_15
tier: 4
seed: 403316
reference: {answer: '(board f3 p4)

    (up f3 f5)

    (board f5 p5)

    (depart f5 p4)

    (board f5 p3)

    (board f5 p2)

    (down f5 f3)

    (depart f3 p3)

    (up f3 f6)

    (depart f6 p5)

    (board f6 p1)

    (down f6 f1)

    (depart f1 p2)

    (depart f1 p1)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.551}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n   \
  \ (above f2 f6)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f4 f5)\n    (above\
  \ f4 f6)\n    (above f5 f6)\n    (lift-at f3)\n    (origin p1 f6)\n    (destin p1 f1)\n    (origin p2\
  \ f5)\n    (destin p2 f1)\n    (origin p3 f5)\n    (destin p3 f3)\n    (origin p4 f3)\n    (destin p4\
  \ f5)\n    (origin p5 f5)\n    (destin p5 f6))\n  (:goal (and\n      (served p1)\n      (served p2)\n\
  \      (served p3)\n      (served p4)\n      (served p5))))\n"
objects: 11
