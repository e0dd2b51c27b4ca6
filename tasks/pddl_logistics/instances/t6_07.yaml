task: pddl_logistics
id: t6_07
tier: 6
seed: 603508
reference: {answer: '(fly-airplane plane1 c2-l1 c1-l1)

    (drive-truck truck1 c1-l1 c1-l2 city1)

    (load-truck pkg2 truck1 c1-l2)

    (load-truck pkg1 truck1 c1-l2)

    (drive-truck truck1 c1-l2 c1-l1 city1)

    (unload-truck pkg2 truck1 c1-l1)

    (unload-truck pkg1 truck1 c1-l1)

    (load-airplane pkg2 plane1 c1-l1)

    (fly-airplane plane1 c1-l1 c3-l1)

    (unload-airplane pkg2 plane1 c3-l1)

    (load-truck pkg2 truck3 c3-l1)

    (drive-truck truck3 c3-l1 c3-l2 city3)

    (load-truck pkg4 truck3 c3-l2)

    (unload-truck pkg2 truck3 c3-l2)

    (drive-truck truck3 c3-l2 c3-l1 city3)

    (unload-truck pkg4 truck3 c3-l1)

    (load-airplane pkg4 plane1 c3-l1)

    (fly-airplane plane1 c3-l1 c1-l1)

    (unload-airplane pkg4 plane1 c1-l1)

    (load-truck pkg4 truck1 c1-l1)

    (drive-truck truck1 c1-l1 c1-l2 city1)

    (unload-truck pkg4 truck1 c1-l2)', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.827}
problem: "(define (problem logistics)\n  (:domain logistics)\n  (:objects\n    truck1 truck2 truck3 -\
  \ truck\n    plane1 - airplane\n    pkg1 pkg2 pkg3 pkg4 - package\n    city1 city2 city3 - city\n  \
  \  c1-l1 c2-l1 c3-l1 - airport\n    c1-l2 c2-l2 c3-l2 - location)\n  (:init\n    (in-city c1-l1 city1)\n\
  \    (in-city c1-l2 city1)\n    (in-city c2-l1 city2)\n    (in-city c2-l2 city2)\n    (in-city c3-l1\
  \ city3)\n    (in-city c3-l2 city3)\n    (at truck1 c1-l1)\n    (at truck2 c2-l1)\n    (at truck3 c3-l1)\n\
  \    (at plane1 c2-l1)\n    (at pkg1 c1-l2)\n    (at pkg2 c1-l2)\n    (at pkg3 c1-l1)\n    (at pkg4\
  \ c3-l2))\n  (:goal (and\n      (at pkg1 c1-l1)\n      (at pkg2 c3-l2)\n      (at pkg3 c1-l1)\n    \
  \  (at pkg4 c1-l2))))\n"
objects: 17
