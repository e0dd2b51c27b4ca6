task: pddl_miconic
id: t7_15
tier: 7
seed: 703316
reference: {answer: '(board f2 p7)

    (board f2 p4)

    (up f2 f7)

    (board f7 p3)

    (down f7 f3)

    (depart f3 p3)

    (up f3 f8)

    (depart f8 p4)

    (board f8 p2)

    (board f8 p1)

    (down f8 f2)

    (depart f2 p1)

    (up f2 f6)

    (board f6 p6)

    (board f6 p5)

    (down f6 f1)

    (depart f1 p7)

    (depart f1 p5)

    (depart f1 p2)

    (up f1 f9)

    (board f9 p8)

    (depart f9 p6)

    (down f9 f6)

    (depart f6 p8)', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.486}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 p7 p8 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 f8 f9 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above\
  \ f1 f4)\n    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f1 f8)\n    (above f1\
  \ f9)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n\
  \    (above f2 f8)\n    (above f2 f9)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n   \
  \ (above f3 f7)\n    (above f3 f8)\n    (above f3 f9)\n    (above f4 f5)\n    (above f4 f6)\n    (above\
  \ f4 f7)\n    (above f4 f8)\n    (above f4 f9)\n    (above f5 f6)\n    (above f5 f7)\n    (above f5\
  \ f8)\n    (above f5 f9)\n    (above f6 f7)\n    (above f6 f8)\n    (above f6 f9)\n    (above f7 f8)\n\
  \    (above f7 f9)\n    (above f8 f9)\n    (lift-at f2)\n    (origin p1 f8)\n    (destin p1 f2)\n  \
  \  (origin p2 f8)\n    (destin p2 f1)\n    (origin p3 f7)\n    (destin p3 f3)\n    (origin p4 f2)\n\
  \    (destin p4 f8)\n    (origin p5 f6)\n    (destin p5 f1)\n    (origin p6 f6)\n    (destin p6 f9)\n\
  \    (origin p7 f2)\n    (destin p7 f1)\n    (origin p8 f9)\n    (destin p8 f6))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served p5)\n     \
  \ (served p6)\n      (served p7)\n      (served p8))))\n"
objects: 17
