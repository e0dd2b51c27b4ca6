task: pddl_miconic
id: t5_09
tier: 5
seed: 503310
reference: {answer: '(down f3 f2)

    (board f2 p4)

    (up f2 f4)

    (board f4 p5)

    (down f4 f1)

    (board f1 p6)

    (depart f1 p5)

    (depart f1 p4)

    (board f1 p2)

    (up f1 f6)

    (depart f6 p6)

    (board f6 p3)

    (depart f6 p2)

    (board f6 p1)

    (down f6 f1)

    (depart f1 p3)

    (up f1 f3)

    (depart f3 p1)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.685}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 p6 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 f7 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f1 f7)\n    (above f2 f3)\n    (above f2 f4)\n   \
  \ (above f2 f5)\n    (above f2 f6)\n    (above f2 f7)\n    (above f3 f4)\n    (above f3 f5)\n    (above\
  \ f3 f6)\n    (above f3 f7)\n    (above f4 f5)\n    (above f4 f6)\n    (above f4 f7)\n    (above f5\
  \ f6)\n    (above f5 f7)\n    (above f6 f7)\n    (lift-at f3)\n    (origin p1 f6)\n    (destin p1 f3)\n\
  \    (origin p2 f1)\n    (destin p2 f6)\n    (origin p3 f6)\n    (destin p3 f1)\n    (origin p4 f2)\n\
  \    (destin p4 f1)\n    (origin p5 f4)\n    (destin p5 f1)\n    (origin p6 f1)\n    (destin p6 f6))\n\
  \  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4)\n      (served\
  \ p5)\n      (served p6))))\n"
objects: 13
