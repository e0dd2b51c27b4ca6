task: pddl_miconic
id: t6_15
tier: 6
seed: 603316
reference: {answer: '(board f1 p3)

    (up f1 f8)

    (board f8 p7)

    (board f8 p4)

    (board f8 p2)

    (down f8 f1)

    (depart f1 p2)

    (up f1 f3)

    (depart f3 p4)

    (up f3 f4)

    (depart f4 p7)

    (up f4 f5)

    (depart f5 p3)

    (board f5 p1)

    (up f5 f7)

    (board f7 p6)

    (board f7 p5)

    (depart f7 p1)

    (down f7 f2)

    (depart f2 p5)

    (up f2 f5)

    (depart f5 p6)', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.534}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 p7 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 f8 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1\
  \ f4)\n    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f1 f8)\n    (above f2 f3)\n\
  \    (above f2 f4)\n    (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f2 f8)\n   \
  \ (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f3 f7)\n    (above f3 f8)\n    (above\
  \ f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f4 f8)\n    (above f5 f6)\n    (above f5\
  \ f7)\n    (above f5 f8)\n    (above f6 f7)\n    (above f6 f8)\n    (above f7 f8)\n    (lift-at f1)\n\
  \    (origin p1 f5)\n    (destin p1 f7)\n    (origin p2 f8)\n    (destin p2 f1)\n    (origin p3 f1)\n\
  \    (destin p3 f5)\n    (origin p4 f8)\n    (destin p4 f3)\n    (origin p5 f7)\n    (destin p5 f2)\n\
  \    (origin p6 f7)\n    (destin p6 f5)\n    (origin p7 f8)\n    (destin p7 f4))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served p5)\n     \
  \ (served p6)\n      (served p7))))\n"
objects: 15
