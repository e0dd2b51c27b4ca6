task: pddl_ferry
id: t7_19
tier: 7
seed: 703220
reference: {answer: '(board car5 loc2)

    (sail loc2 loc4)

    (debark car5 loc4)

    (sail loc4 loc1)

    (board car1 loc1)

    (sail loc1 loc3)

    (debark car1 loc3)

    (sail loc3 loc1)

    (board car3 loc1)

    (sail loc1 loc6)

    (debark car3 loc6)

    (board car2 loc6)

    (sail loc6 loc5)

    (debark car2 loc5)

    (sail loc5 loc2)

    (board car6 loc2)

    (sail loc2 loc4)

    (debark car6 loc4)

    (board car8 loc4)

    (sail loc4 loc6)

    (debark car8 loc6)

    (sail loc6 loc2)

    (board car4 loc2)

    (sail loc2 loc6)

    (debark car4 loc6)', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.816}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 car5 car6 car7\
  \ car8 - car\n    loc1 loc2 loc3 loc4 loc5 loc6 - location)\n  (:init\n    (at-ferry loc2)\n    (empty-ferry)\n\
  \    (at car1 loc1)\n    (at car2 loc6)\n    (at car3 loc1)\n    (at car4 loc2)\n    (at car5 loc2)\n\
  \    (at car6 loc2)\n    (at car7 loc2)\n    (at car8 loc4))\n  (:goal (and\n      (at car1 loc3)\n\
  \      (at car2 loc5)\n      (at car3 loc6)\n      (at car4 loc6)\n      (at car5 loc4)\n      (at car6\
  \ loc4)\n      (at car7 loc2)\n      (at car8 loc6))))\n"
objects: 14
