task: pddl_miconic
id: t6_00
tier: 6
seed: 603301
reference: {answer: '(down f6 f3)

    (board f3 p1)

    (down f3 f1)

    (board f1 p5)

    (depart f1 p1)

    (up f1 f4)

    (board f4 p3)

    (up f4 f7)

    (board f7 p6)

    (board f7 p4)

    (depart f7 p3)

    (down f7 f6)

    (depart f6 p4)

    (down f6 f2)

    (depart f2 p5)

    (board f2 p2)

    (up f2 f5)

    (board f5 p7)

    (depart f5 p6)

    (depart f5 p2)

    (down f5 f2)

    (depart f2 p7)', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.602}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 p7 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 f8 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1\
  \ f4)\n    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f1 f8)\n    (above f2 f3)\n\
  \    (above f2 f4)\n    (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f2 f8)\n   \
  \ (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f3 f7)\n    (above f3 f8)\n    (above\
  \ f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f4 f8)\n    (above f5 f6)\n    (above f5\
  \ f7)\n    (above f5 f8)\n    (above f6 f7)\n    (above f6 f8)\n    (above f7 f8)\n    (lift-at f6)\n\
  \    (origin p1 f3)\n    (destin p1 f1)\n    (origin p2 f2)\n    (destin p2 f5)\n    (origin p3 f4)\n\
  \    (destin p3 f7)\n    (origin p4 f7)\n    (destin p4 f6)\n    (origin p5 f1)\n    (destin p5 f2)\n\
  \    (origin p6 f7)\n    (destin p6 f5)\n    (origin p7 f5)\n    (destin p7 f2))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served p5)\n     \
  \ (served p6)\n      (served p7))))\n"
objects: 15
