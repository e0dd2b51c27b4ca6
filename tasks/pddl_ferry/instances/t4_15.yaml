task: pddl_ferry
id: t4_15
tier: 4
seed: 403216
reference: {answer: '(sail loc2 loc4)

    (board car5 loc4)

    (sail loc4 loc1)

    (debark car5 loc1)

    (board car3 loc1)

    (sail loc1 loc3)

    (debark car3 loc3)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.358}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 car5 - car\n\
  \    loc1 loc2 loc3 loc4 - location)\n  (:init\n    (at-ferry loc2)\n    (empty-ferry)\n    (at car1\
  \ loc1)\n    (at car2 loc4)\n    (at car3 loc1)\n    (at car4 loc3)\n    (at car5 loc4))\n  (:goal (and\n\
  \      (at car1 loc1)\n      (at car2 loc4)\n      (at car3 loc3)\n      (at car4 loc3)\n      (at car5\
  \ loc1))))\n"
objects: 9
