task: pddl_logistics
id: t1_09
tier: 1
seed: 103518
reference: {answer: '(load-truck pkg1 truck2 c2-l2)

    (drive-truck truck2 c2-l2 c2-l1 city2)

    (unload-truck pkg1 truck2 c2-l1)

    (load-airplane pkg1 plane1 c2-l1)

    (fly-airplane plane1 c2-l1 c1-l1)

    (unload-airplane pkg1 plane1 c1-l1)', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.72}
problem: "(define (problem logistics)\n  (:domain logistics)\n  (:objects\n    truck1 truck2 - truck\n\
  \    plane1 - airplane\n    pkg1 - package\n    city1 city2 - city\n    c1-l1 c2-l1 - airport\n    c1-l2\
  \ c2-l2 - location)\n  (:init\n    (in-city c1-l1 city1)\n    (in-city c1-l2 city1)\n    (in-city c2-l1\
  \ city2)\n    (in-city c2-l2 city2)\n    (at truck1 c1-l2)\n    (at truck2 c2-l2)\n    (at plane1 c2-l1)\n\
  \    (at pkg1 c2-l2))\n  (:goal (and\n      (at pkg1 c1-l1))))\n"
objects: 10
