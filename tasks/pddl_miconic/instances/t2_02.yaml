task: pddl_miconic
id: t2_02
tier: 2
seed: 203303
reference: {answer: '(up f1 f2)

    (board f2 p2)

    (up f2 f3)

    (board f3 p3)

    (up f3 f4)

    (depart f4 p3)

    (depart f4 p2)

    (board f4 p1)

    (down f4 f1)

    (depart f1 p1)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.521}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 - passenger\n    f1\
  \ f2 f3 f4 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n    (above f2\
  \ f3)\n    (above f2 f4)\n    (above f3 f4)\n    (lift-at f1)\n    (origin p1 f4)\n    (destin p1 f1)\n\
  \    (origin p2 f2)\n    (destin p2 f4)\n    (origin p3 f3)\n    (destin p3 f4))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3))))\n"
objects: 7
