task: pddl_miconic
id: t7_02
tier: 7
seed: 703303
reference: {answer: '(down f9 f2)

    (board f2 p6)

    (up f2 f4)

    (board f4 p2)

    (up f4 f6)

    (board f6 p8)

    (depart f6 p2)

    (down f6 f5)

    (depart f5 p8)

    (board f5 p3)

    (up f5 f7)

    (depart f7 p6)

    (board f7 p1)

    (down f7 f3)

    (board f3 p5)

    (board f3 p4)

    (depart f3 p1)

    (down f3 f1)

    (depart f1 p5)

    (depart f1 p3)

    (up f1 f8)

    (board f8 p7)

    (depart f8 p4)

    (up f8 f9)

    (depart f9 p7)', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.498}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 p7 p8 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 f8 f9 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above\
  \ f1 f4)\n    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f1 f8)\n    (above f1\
  \ f9)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n\
  \    (above f2 f8)\n    (above f2 f9)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n   \
  \ (above f3 f7)\n    (above f3 f8)\n    (above f3 f9)\n    (above f4 f5)\n    (above f4 f6)\n    (above\
  \ f4 f7)\n    (above f4 f8)\n    (above f4 f9)\n    (above f5 f6)\n    (above f5 f7)\n    (above f5\
  \ f8)\n    (above f5 f9)\n    (above f6 f7)\n    (above f6 f8)\n    (above f6 f9)\n    (above f7 f8)\n\
  \    (above f7 f9)\n    (above f8 f9)\n    (lift-at f9)\n    (origin p1 f7)\n    (destin p1 f3)\n  \
  \  (origin p2 f4)\n    (destin p2 f6)\n    (origin p3 f5)\n    (destin p3 f1)\n    (origin p4 f3)\n\
  \    (destin p4 f8)\n    (origin p5 f3)\n    (destin p5 f1)\n    (origin p6 f2)\n    (destin p6 f7)\n\
  \    (origin p7 f8)\n    (destin p7 f9)\n    (origin p8 f6)\n    (destin p8 f5))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served p5)\n     \
  \ (served p6)\n      (served p7)\n      (served p8))))\n"
objects: 17
