task: pddl_miconic
id: t4_05
tier: 4
seed: 403306
reference: {answer: '(board f2 p5)

    (down f2 f1)

    (board f1 p4)

    (up f1 f3)

    (depart f3 p4)

    (up f3 f4)

    (board f4 p2)

    (board f4 p1)

    (up f4 f5)

    (depart f5 p5)

    (depart f5 p1)

    (up f5 f6)

    (board f6 p3)

    (depart f6 p2)

    (down f6 f4)

    (depart f4 p3)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.576}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n   \
  \ (above f2 f6)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f4 f5)\n    (above\
  \ f4 f6)\n    (above f5 f6)\n    (lift-at f2)\n    (origin p1 f4)\n    (destin p1 f5)\n    (origin p2\
  \ f4)\n    (destin p2 f6)\n    (origin p3 f6)\n    (destin p3 f4)\n    (origin p4 f1)\n    (destin p4\
  \ f3)\n    (origin p5 f2)\n    (destin p5 f5))\n  (:goal (and\n      (served p1)\n      (served p2)\n\
  \      (served p3)\n      (served p4)\n      (served p5))))\n"
objects: 11
