task: pddl_ferry
id: t3_00
tier: 3
seed: 303201
reference: {answer: '(board car3 loc3)

    (sail loc3 loc4)

    (debark car3 loc4)

    (sail loc4 loc2)

    (board car2 loc2)

    (sail loc2 loc3)

    (debark car2 loc3)

    (board car4 loc3)

    (sail loc3 loc4)

    (debark car4 loc4)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.414}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 - car\n   \
  \ loc1 loc2 loc3 loc4 - location)\n  (:init\n    (at-ferry loc3)\n    (empty-ferry)\n    (at car1 loc2)\n\
  \    (at car2 loc2)\n    (at car3 loc3)\n    (at car4 loc3))\n  (:goal (and\n      (at car1 loc2)\n\
  \      (at car2 loc3)\n      (at car3 loc4)\n      (at car4 loc4))))\n"
objects: 8
