task: pddl_ferry
id: t2_16
tier: 2
seed: 203218
reference: {answer: '(sail loc3 loc2)

    (board car2 loc2)

    (sail loc2 loc3)

    (debark car2 loc3)

    (sail loc3 loc2)

    (board car3 loc2)

    (sail loc2 loc3)

    (debark car3 loc3)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.403}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 - car\n    loc1\
  \ loc2 loc3 - location)\n  (:init\n    (at-ferry loc3)\n    (empty-ferry)\n    (at car1 loc2)\n    (at\
  \ car2 loc2)\n    (at car3 loc2))\n  (:goal (and\n      (at car1 loc2)\n      (at car2 loc3)\n     \
  \ (at car3 loc3))))\n"
objects: 6
