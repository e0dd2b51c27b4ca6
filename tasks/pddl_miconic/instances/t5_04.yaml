task: pddl_miconic
id: t5_04
tier: 5
seed: 503305
reference: {answer: '(board f3 p5)

    (down f3 f1)

    (depart f1 p5)

    (up f1 f4)

    (board f4 p1)

    (up f4 f5)

    (board f5 p3)

    (depart f5 p1)

    (up f5 f6)

    (board f6 p6)

    (down f6 f2)

    (depart f2 p6)

    (board f2 p4)

    (depart f2 p3)

    (board f2 p2)

    (up f2 f7)

    (depart f7 p4)

    (depart f7 p2)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.688}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f2 f3)\n    (above f2 f4)\n   \
  \ (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f3 f4)\n    (above f3 f5)\n    (above\
  \ f3 f6)\n    (above f3 f7)\n    (above f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f5\
  \ f6)\n    (above f5 f7)\n    (above f6 f7)\n    (lift-at f3)\n    (origin p1 f4)\n    (destin p1 f5)\n\
  \    (origin p2 f2)\n    (destin p2 f7)\n    (origin p3 f5)\n    (destin p3 f2)\n    (origin p4 f2)\n\
  \    (destin p4 f7)\n    (origin p5 f3)\n    (destin p5 f1)\n    (origin p6 f6)\n    (destin p6 f2))\n\
  \  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served\
  \ p5)\n      (served p6))))\n"
objects: 13
