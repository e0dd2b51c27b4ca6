task: pddl_ferry
id: t3_09
tier: 3
seed: 303210
reference: {answer: '(board car1 loc2)

    (sail loc2 loc3)

    (debark car1 loc3)

    (sail loc3 loc4)

    (board car4 loc4)

    (sail loc4 loc3)

    (debark car4 loc3)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.346}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 car4 - car\n   \
  \ loc1 loc2 loc3 loc4 - location)\n  (:init\n    (at-ferry loc2)\n    (empty-ferry)\n    (at car1 loc2)\n\
  \    (at car2 loc1)\n    (at car3 loc2)\n    (at car4 loc4))\n  (:goal (and\n      (at car1 loc3)\n\
  \      (at car2 loc1)\n      (at car3 loc2)\n      (at car4 loc3))))\n"
objects: 8
