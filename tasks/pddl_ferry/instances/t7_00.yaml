task: pddl_ferry
id: t7_00
tier: 7
seed: 703201
reference: {answer: '(board car3 loc4)

    (sail loc4 loc3)

    (debark car3 loc3)

    (sail loc3 loc2)

    (board car7 loc2)

    (sail loc2 loc5)

    (debark car7 loc5)

    (sail loc5 loc2)

    (board car8 loc2)

    (sail loc2 loc1)

    (debark car8 loc1)

    (board car4 loc1)

    (sail loc1 loc3)

    (debark car4 loc3)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.389}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 car5 car6 car7\
  \ car8 - car\n    loc1 loc2 loc3 loc4 loc5 loc6 - location)\n  (:init\n    (at-ferry loc4)\n    (empty-ferry)\n\
  \    (at car1 loc5)\n    (at car2 loc3)\n    (at car3 loc4)\n    (at car4 loc1)\n    (at car5 loc4)\n\
  \    (at car6 loc1)\n    (at car7 loc2)\n    (at car8 loc2))\n  (:goal (and\n      (at car1 loc5)\n\
  \      (at car2 loc3)\n      (at car3 loc3)\n      (at car4 loc3)\n      (at car5 loc4)\n      (at car6\
  \ loc1)\n      (at car7 loc5)\n      (at car8 loc1))))\n"
objects: 14
