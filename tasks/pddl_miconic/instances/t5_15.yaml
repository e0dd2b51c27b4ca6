task: pddl_miconic
id: t5_15
tier: 5
seed: 503316
reference: {answer: '(down f4 f2)

    (board f2 p1)

    (up f2 f6)

    (board f6 p6)

    (board f6 p4)

    (up f6 f7)

    (board f7 p3)

    (board f7 p2)

    (down f7 f3)

    (depart f3 p6)

    (depart f3 p2)

    (up f3 f5)

    (board f5 p5)

    (depart f5 p4)

    (depart f5 p3)

    (down f5 f1)

    (depart f1 p5)

    (depart f1 p1)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.528}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f2 f3)\n    (above f2 f4)\n   \
  \ (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f3 f4)\n    (above f3 f5)\n    (above\
  \ f3 f6)\n    (above f3 f7)\n    (above f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f5\
  \ f6)\n    (above f5 f7)\n    (above f6 f7)\n    (lift-at f4)\n    (origin p1 f2)\n    (destin p1 f1)\n\
  \    (origin p2 f7)\n    (destin p2 f3)\n    (origin p3 f7)\n    (destin p3 f5)\n    (origin p4 f6)\n\
  \    (destin p4 f5)\n    (origin p5 f5)\n    (destin p5 f1)\n    (origin p6 f6)\n    (destin p6 f3))\n\
  \  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served\
  \ p5)\n      (served p6))))\n"
objects: 13
