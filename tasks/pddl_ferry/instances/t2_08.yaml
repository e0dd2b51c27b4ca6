task: pddl_ferry
id: t2_08
tier: 2
seed: 203210
reference: {answer: '(sail loc3 loc1)

    (board car3 loc1)

    (sail loc1 loc3)

    (debark car3 loc3)', cost: 4.0, lower_bound: 4.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.401}
problem: "(define (problem ferry)\n  (:domain ferry)\n  (:objects\n    car1 car2 car3 - car\n    loc1\
  \ loc2 loc3 - location)\n  (:init\n    (at-ferry loc3)\n    (empty-ferry)\n    (at car1 loc3)\n    (at\
  \ car2 loc1)\n    (at car3 loc1))\n  (:goal (and\n      (at car1 loc3)\n      (at car2 loc1)\n     \
  \ (at car3 loc3))))\n"
objects: 6
