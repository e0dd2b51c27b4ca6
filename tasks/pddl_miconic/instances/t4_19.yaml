task: pddl_miconic
id: t4_19
tier: 4
seed: 403320
reference: {answer: '(board f5 p2)

    (board f5 p1)

    (down f5 f2)

    (board f2 p5)

    (board f2 p4)

    (down f2 f1)

    (depart f1 p5)

    (depart f1 p4)

    (up f1 f4)

    (board f4 p3)

    (depart f4 p1)

    (down f4 f3)

    (depart f3 p3)

    (depart f3 p2)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.038}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n   \
  \ (above f2 f6)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f4 f5)\n    (above\
  \ f4 f6)\n    (above f5 f6)\n    (lift-at f5)\n    (origin p1 f5)\n    (destin p1 f4)\n    (origin p2\
  \ f5)\n    (destin p2 f3)\n    (origin p3 f4)\n    (destin p3 f3)\n    (origin p4 f2)\n    (destin p4\
  \ f1)\n    (origin p5 f2)\n    (destin p5 f1))\n  (:goal (and\n      (served p1)\n      (served p2)\n\
  \      (served p3)\n      (served p4)\n      (served p5))))\n"
objects: 11
