task: pddl_ferry
id: t1_19
tier: 1
seed: 103243
reference: {answer: '(board car2 loc1)

    (sail loc1 loc2)

    (debark car2 loc2)', cost: 3.0, lower_bound: 3.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.356}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 - car\n    loc1 loc2\
  \ - location)\n  (:init\n    (at-ferry loc1)\n    (empty-ferry)\n    (at car1 loc1)\n    (at car2 loc1))\n\
  \  (:goal (and\n      (at car1 loc1)\n      (at car2 loc2))))\n"
objects: 4
