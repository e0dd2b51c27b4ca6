task: pddl_ferry
id: t4_16
tier: 4
seed: 403217
reference: {answer: '(sail loc1 loc2)

    (board car1 loc2)

    (sail loc2 loc3)

    (debark car1 loc3)

    (board car3 loc3)

    (sail loc3 loc4)

    (debark car3 loc4)

    (board car2 loc4)

    (sail loc4 loc3)

    (debark car2 loc3)

    (board car4 loc3)

    (sail loc3 loc1)

    (debark car4 loc1)

    (sail loc1 loc3)

    (board car5 loc3)

    (sail loc3 loc1)

    (debark car5 loc1)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.374}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 car5 - car\n\
  \    loc1 loc2 loc3 loc4 - location)\n  (:init\n    (at-ferry loc1)\n    (empty-ferry)\n    (at car1\
  \ loc2)\n    (at car2 loc4)\n    (at car3 loc3)\n    (at car4 loc3)\n    (at car5 loc3))\n  (:goal (and\n\
  \      (at car1 loc3)\n      (at car2 loc3)\n      (at car3 loc4)\n      (at car4 loc1)\n      (at car5\
  \ loc1))))\n"
objects: 9
