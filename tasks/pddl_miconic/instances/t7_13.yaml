task: pddl_miconic
id: t7_13
tier: 7
seed: 703314
reference: {answer: '(down f3 f1)

    (board f1 p8)

    (board f1 p7)

    (board f1 p2)

    (board f1 p1)

    (up f1 f6)

    (depart f6 p7)

    (up f6 f8)

    (depart f8 p8)

    (board f8 p6)

    (down f8 f5)

    (depart f5 p6)

    (board f5 p4)

    (up f5 f7)

    (depart f7 p4)

    (board f7 p3)

    (depart f7 p2)

    (up f7 f9)

    (board f9 p5)

    (down f9 f3)

    (depart f3 p5)

    (depart f3 p3)

    (depart f3 p1)', cost: 23.0, lower_bound: 23.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.489}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 p7 p8 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 f8 f9 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above\
  \ f1 f4)\n    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f1 f8)\n    (above f1\
  \ f9)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n\
  \    (above f2 f8)\n    (above f2 f9)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n   \
  \ (above f3 f7)\n    (above f3 f8)\n    (above f3 f9)\n    (above f4 f5)\n    (above f4 f6)\n    (above\
  \ f4 f7)\n    (above f4 f8)\n    (above f4 f9)\n    (above f5 f6)\n    (above f5 f7)\n    (above f5\
  \ f8)\n    (above f5 f9)\n    (above f6 f7)\n    (above f6 f8)\n    (above f6 f9)\n    (above f7 f8)\n\
  \    (above f7 f9)\n    (above f8 f9)\n    (lift-at f3)\n    (origin p1 f1)\n    (destin p1 f3)\n  \
  \  (origin p2 f1)\n    (destin p2 f7)\n    (origin p3 f7)\n    (destin p3 f3)\n    (origin p4 f5)\n\
  \    (destin p4 f7)\n    (origin p5 f9)\n    (destin p5 f3)\n    (origin p6 f8)\n    (destin p6 f5)\n\
  \    (origin p7 f1)\n    (destin p7 f6)\n    (origin p8 f1)\n    (destin p8 f8))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served p5)\n     \
  \ (served p6)\n      (served p7)\n      (served p8))))\n"
objects: 17
