task: pddl_miconic
id: t4_12
tier: 4
seed: 403313
reference: {answer: '(down f2 f1)

    (board f1 p3)

    (board f1 p1)

    (up f1 f3)

    (board f3 p2)

    (depart f3 p1)

    (up f3 f5)

    (board f5 p4)

    (up f5 f6)

    (board f6 p5)

    (depart f6 p4)

    (depart f6 p3)

    (down f6 f2)

    (depart f2 p5)

    (depart f2 p2)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.511}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 p5 - passenger\n\
  \    f1 f2 f3 f4 f5 f6 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n\
  \    (above f1 f5)\n    (above f1 f6)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n   \
  \ (above f2 f6)\n    (above f3 f4)\n    (above f3 f5)\n    (above f3 f6)\n    (above f4 f5)\n    (above\
  \ f4 f6)\n    (above f5 f6)\n    (lift-at f2)\n    (origin p1 f1)\n    (destin p1 f3)\n    (origin p2\
  \ f3)\n    (destin p2 f2)\n    (origin p3 f1)\n    (destin p3 f6)\n    (origin p4 f5)\n    (destin p4\
  \ f6)\n    (origin p5 f6)\n    (destin p5 f2))\n  (:goal (and\n      (served p1)\n      (served p2)\n\
  \      (served p3)\n      (served p4)\n      (served p5))))\n"
objects: 11
