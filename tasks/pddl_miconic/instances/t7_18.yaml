task: pddl_miconic
id: t7_18
tier: 7
seed: 703319
reference: {answer: '(board f6 p8)

    (board f6 p7)

    (board f6 p4)

    (down f6 f2)

    (board f2 p5)

    (up f2 f3)

    (board f3 p1)

    (up f3 f4)

    (board f4 p3)

    (up f4 f5)

    (board f5 p6)

    (depart f5 p3)

    (down f5 f1)

    (depart f1 p8)

    (depart f1 p6)

    (up f1 f7)

    (depart f7 p7)

    (depart f7 p4)

    (up f7 f8)

    (board f8 p2)

    (down f8 f6)

    (depart f6 p5)

    (depart f6 p2)

    (up f6 f9)

    (depart f9 p1)', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.58}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 p7 p8 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 f8 f9 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above\
  \ f1 f4)\n    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f1 f8)\n    (above f1\
  \ f9)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n\
  \    (above f2 f8)\n    (above f2 f9)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n   \
  \ (above f3 f7)\n    (above f3 f8)\n    (above f3 f9)\n    (above f4 f5)\n    (above f4 f6)\n    (above\
  \ f4 f7)\n    (above f4 f8)\n    (above f4 f9)\n    (above f5 f6)\n    (above f5 f7)\n    (above f5\
  \ f8)\n    (above f5 f9)\n    (above f6 f7)\n    (above f6 f8)\n    (above f6 f9)\n    (above f7 f8)\n\
  \    (above f7 f9)\n    (above f8 f9)\n    (lift-at f6)\n    (origin p1 f3)\n    (destin p1 f9)\n  \
  \  (origin p2 f8)\n    (destin p2 f6)\n    (origin p3 f4)\n    (destin p3 f5)\n    (origin p4 f6)\n\
  \    (destin p4 f7)\n    (origin p5 f2)\n    (destin p5 f6)\n    (origin p6 f5)\n    (destin p6 f1)\n\
  \    (origin p7 f6)\n    (destin p7 f7)\n    (origin p8 f6)\n    (destin p8 f1))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served p5)\n     \
  \ (served p6)\n      (served p7)\n      (served p8))))\n"
objects: 17
