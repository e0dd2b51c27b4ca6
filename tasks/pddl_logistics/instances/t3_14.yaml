task: pddl_logistics
id: t3_14
tier: 3
seed: 303515
reference: {answer: '(load-truck pkg1 truck1 c1-l2)

    (load-airplane pkg3 plane1 c2-l1)

    (fly-airplane plane1 c2-l1 c1-l1)

    (unload-airplane pkg3 plane1 c1-l1)

    (drive-truck truck1 c1-l2 c1-l1 city1)

    (load-truck pkg3 truck1 c1-l1)

    (unload-truck pkg1 truck1 c1-l1)

    (drive-truck truck1 c1-l1 c1-l2 city1)

    (unload-truck pkg3 truck1 c1-l2)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.461}
problem: "(define (problem logistics)\n  (:domain logistics)\n  (:objects\n    truck1 truck2 - truck\n\
  \    plane1 - airplane\n    pkg1 pkg2 pkg3 - package\n    city1 city2 - city\n    c1-l1 c2-l1 - airport\n\
  \    c1-l2 c2-l2 - location)\n  (:init\n    (in-city c1-l1 city1)\n    (in-city c1-l2 city1)\n    (in-city\
  \ c2-l1 city2)\n    (in-city c2-l2 city2)\n    (at truck1 c1-l2)\n    (at truck2 c2-l1)\n    (at plane1\
  \ c2-l1)\n    (at pkg1 c1-l2)\n    (at pkg2 c1-l2)\n    (at pkg3 c2-l1))\n  (:goal (and\n      (at pkg1\
  \ c1-l1)\n      (at pkg2 c1-l2)\n      (at pkg3 c1-l2))))\n"
objects: 12
