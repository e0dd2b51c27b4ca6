task: pddl_miconic
id: t5_05
tier: 5
seed: 503306
reference: {answer: '(board f4 p5)

    (down f4 f1)

    (depart f1 p5)

    (board f1 p1)

    (up f1 f6)

    (board f6 p6)

    (down f6 f3)

    (depart f3 p6)

    (board f3 p4)

    (up f3 f5)

    (depart f5 p4)

    (up f5 f7)

    (board f7 p2)

    (down f7 f2)

    (board f2 p3)

    (depart f2 p2)

    (depart f2 p1)

    (up f2 f4)

    (depart f4 p3)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.763}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f2 f3)\n    (above f2 f4)\n   \
  \ (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f3 f4)\n    (above f3 f5)\n    (above\
  \ f3 f6)\n    (above f3 f7)\n    (above f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f5\
  \ f6)\n    (above f5 f7)\n    (above f6 f7)\n    (lift-at f4)\n    (origin p1 f1)\n    (destin p1 f2)\n\
  \    (origin p2 f7)\n    (destin p2 f2)\n    (origin p3 f2)\n    (destin p3 f4)\n    (origin p4 f3)\n\
  \    (destin p4 f5)\n    (origin p5 f4)\n    (destin p5 f1)\n    (origin p6 f6)\n    (destin p6 f3))\n\
  \  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served\
  \ p5)\n      (served p6))))\n"
objects: 13
