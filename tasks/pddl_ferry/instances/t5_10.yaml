task: pddl_ferry
id: t5_10
tier: 5
seed: 503211
reference: {answer: '(board car5 loc1)

    (sail loc1 loc2)

    (debark car5 loc2)

    (board car4 loc2)

    (sail loc2 loc3)

    (debark car4 loc3)

    (sail loc3 loc1)

    (board car6 loc1)

    (sail loc1 loc5)

    (debark car6 loc5)

    (board car1 loc5)

    (sail loc5 loc3)

    (debark car1 loc3)

    (sail loc3 loc5)

    (board car3 loc5)

    (sail loc5 loc3)

    (debark car3 loc3)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.352}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 car5 car6 -\
  \ car\n    loc1 loc2 loc3 loc4 loc5 - location)\n  (:init\n    (at-ferry loc1)\n    (empty-ferry)\n\
  \    (at car1 loc5)\n    (at car2 loc5)\n    (at car3 loc5)\n    (at car4 loc2)\n    (at car5 loc1)\n\
  \    (at car6 loc1))\n  (:goal (and\n      (at car1 loc3)\n      (at car2 loc5)\n      (at car3 loc3)\n\
  \      (at car4 loc3)\n      (at car5 loc2)\n      (at car6 loc5))))\n"
objects: 11
