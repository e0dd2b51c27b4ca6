task: pddl_miconic
id: t1_15
tier: 1
seed: 103316
reference: {answer: '(board f1 p1)

    (up f1 f2)

    (board f2 p2)

    (down f2 f1)

    (depart f1 p2)

    (up f1 f3)

    (depart f3 p1)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.34}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 - passenger\n    f1 f2\
  \ f3 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f2 f3)\n    (lift-at f1)\n\
  \    (origin p1 f1)\n    (destin p1 f3)\n    (origin p2 f2)\n    (destin p2 f1))\n  (:goal (and\n  \
  \    (served p1)\n      (served p2))))\n"
objects: 5
