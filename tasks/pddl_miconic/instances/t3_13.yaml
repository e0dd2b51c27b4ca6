task: pddl_miconic
id: t3_13
tier: 3
seed: 303314
reference: {answer: '(board f1 p3)

    (board f1 p2)

    (up f1 f4)

    (board f4 p4)

    (depart f4 p3)

    (down f4 f2)

    (depart f2 p4)

    (board f2 p1)

    (down f2 f1)

    (depart f1 p1)

    (up f1 f5)

    (depart f5 p2)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.811}
problem: "(define (problem miconic)\n  (:domain miconic)\n  (:objects\n    p1 p2 p3 p4 - passenger\n \
  \   f1 f2 f3 f4 f5 - floor)\n  (:init\n    (above f1 f2)\n    (above f1 f3)\n    (above f1 f4)\n   \
  \ (above f1 f5)\n    (above f2 f3)\n    (above f2 f4)\n    (above f2 f5)\n    (above f3 f4)\n    (above\
  \ f3 f5)\n    (above f4 f5)\n    (lift-at f1)\n    (origin p1 f2)\n    (destin p1 f1)\n    (origin p2\
  \ f1)\n    (destin p2 f5)\n    (origin p3 f1)\n    (destin p3 f4)\n    (origin p4 f4)\n    (destin p4\
  \ f2))\n  (:goal (and\n      (served p1)\n      (served p2)\n      (served p3)\n      (served p4))))\n"
objects: 9
