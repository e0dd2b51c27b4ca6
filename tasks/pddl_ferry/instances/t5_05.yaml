task: pddl_ferry
id: t5_05
tier: 5
seed: 503206
reference: {answer: '(board car3 loc3)

    (sail loc3 loc2)

    (debark car3 loc2)

    (board car2 loc2)

    (sail loc2 loc1)

    (debark car2 loc1)

    (board car1 loc1)

    (sail loc1 loc2)

    (debark car1 loc2)

    (sail loc2 loc1)

    (board car4 loc1)

    (sail loc1 loc3)

    (debark car4 loc3)

    (board car6 loc3)

    (sail loc3 loc1)

    (debark car6 loc1)

    (board car5 loc1)

    (sail loc1 loc3)

    (debark car5 loc3)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.665}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 car5 car6 -\
  \ car\n    loc1 loc2 loc3 loc4 loc5 - location)\n  (:init\n    (at-ferry loc3)\n    (empty-ferry)\n\
  \    (at car1 loc1)\n    (at car2 loc2)\n    (at car3 loc3)\n    (at car4 loc1)\n    (at car5 loc1)\n\
  \    (at car6 loc3))\n  (:goal (and\n      (at car1 loc2)\n      (at car2 loc1)\n      (at car3 loc2)\n\
  \      (at car4 loc3)\n      (at car5 loc3)\n      (at car6 loc1))))\n"
objects: 11
