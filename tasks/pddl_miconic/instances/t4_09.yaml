task: pddl_miconic
id: t4_09
tier: 4
seed: 403310
reference: {answer: '(down f6 f1)

    (board f1 p5)

    (board f1 p3)

    (up f1 f3)

    (board f3 p4)

    (board f3 p1)

    (up f3 f4)

    (board f4 p2)

    (down f4 f2)

    (depart f2 p5)

    (depart f2 p2)

    (up f2 f5)

    (depart f5 p4)

    (up f5 f6)

    (depart f6 p3)

    (depart f6 p1)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.457}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n   \
  \ (above f2 f6)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f4 f5)\n    (above\
  \ f4 f6)\n    (above f5 f6)\n    (lift-at f6)\n    (origin p1 f3)\n    (destin p1 f6)\n    (origin p2\
  \ f4)\n    (destin p2 f2)\n    (origin p3 f1)\n    (destin p3 f6)\n    (origin p4 f3)\n    (destin p4\
  \ f5)\n    (origin p5 f1)\n    (destin p5 f2))\n  (:goal (and\n      (served p1)\n      (served p2)\n\
  \      (served p3)\n      (served p4)\n      (served p5))))\n"
objects: 11
