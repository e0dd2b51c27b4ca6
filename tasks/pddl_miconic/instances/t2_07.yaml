task: pddl_miconic
id: t2_07
tier: 2
seed: 203308
reference: {answer: '(board f2 p3)

    (down f2 f1)

    (depart f1 p3)

    (board f1 p2)

    (up f1 f3)

    (depart f3 p2)

    (up f3 f4)

    (board f4 p1)

    (down f4 f2)

    (depart f2 p1)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.449}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 - passenger\n    f1\
  \ f2 f3 f4 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n    (above f2\
  \ f3)\n    (above f2 f4)\n    (above f3 f4)\n    (lift-at f2)\n    (origin p1 f4)\n    (destin p1 f2)\n\
  \    (origin p2 f1)\n    (destin p2 f3)\n    (origin p3 f2)\n    (destin p3 f1))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2)\n      (served p3))))\n"
objects: 7
