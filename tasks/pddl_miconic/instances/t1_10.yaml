task: pddl_miconic
id: t1_10
tier: 1
seed: 103311
reference: {answer: '(up f2 f3)

    (board f3 p1)

    (down f3 f1)

    (board f1 p2)

    (depart f1 p1)

    (up f1 f2)

    (depart f2 p2)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.358}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 - passenger\n    f1 f2\
  \ f3 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f2 f3)\n    (lift-at f2)\n\
  \    (origin p1 f3)\n    (destin p1 f1)\n    (origin p2 f1)\n    (destin p2 f2))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2))))\n"
objects: 5
