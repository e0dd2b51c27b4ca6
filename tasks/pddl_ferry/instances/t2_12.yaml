task: pddl_ferry
id: t2_12
tier: 2
seed: 203214
reference: {answer: '(sail loc1 loc2)

    (board car2 loc2)

    (sail loc2 loc3)

    (debark car2 loc3)

    (board car1 loc3)

    (sail loc3 loc1)

    (debark car1 loc1)

    (sail loc1 loc3)

    (board car3 loc3)

    (sail loc3 loc1)

    (debark car3 loc1)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.376}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 - car\n    loc1\
  \ loc2 loc3 - location)\n  (:init\n    (at-ferry loc1)\n    (empty-ferry)\n    (at car1 loc3)\n    (at\
  \ car2 loc2)\n    (at car3 loc3))\n  (:goal (and\n      (at car1 loc1)\n      (at car2 loc3)\n     \
  \ (at car3 loc1))))\n"
objects: 6
