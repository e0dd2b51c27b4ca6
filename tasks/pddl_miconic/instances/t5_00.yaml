task: pddl_miconic
id: t5_00
tier: 5
seed: 503301
reference: {answer: '(up f2 f3)

    (board f3 p6)

    (board f3 p5)

    (up f3 f4)

    (board f4 p4)

    (up f4 f5)

    (board f5 p3)

    (down f5 f1)

    (depart f1 p6)

    (depart f1 p3)

    (board f1 p2)

    (board f1 p1)

    (up f1 f6)

    (depart f6 p5)

    (up f6 f7)

    (depart f7 p4)

    (depart f7 p2)

    (depart f7 p1)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.466}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f2 f3)\n    (above f2 f4)\n   \
  \ (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f3 f4)\n    (above f3 f5)\n    (above\
  \ f3 f6)\n    (above f3 f7)\n    (above f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f5\
  \ f6)\n    (above f5 f7)\n    (above f6 f7)\n    (lift-at f2)\n    (origin p1 f1)\n    (destin p1 f7)\n\
  \    (origin p2 f1)\n    (destin p2 f7)\n    (origin p3 f5)\n    (destin p3 f1)\n    (origin p4 f4)\n\
  \    (destin p4 f7)\n    (origin p5 f3)\n    (destin p5 f6)\n    (origin p6 f3)\n    (destin p6 f1))\n\
  \  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served\
  \ p5)\n      (served p6))))\n"
objects: 13
