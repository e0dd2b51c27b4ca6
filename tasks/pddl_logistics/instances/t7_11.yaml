task: pddl_logistics
id: t7_11
tier: 7
seed: 703512
reference: {answer: '(drive-truck truck2 c2-l2 c2-l3 city2)

    (load-truck pkg3 truck2 c2-l3)

    (drive-truck truck2 c2-l3 c2-l1 city2)

    (unload-truck pkg3 truck2 c2-l1)

    (load-truck pkg2 truck1 c1-l3)

    (load-truck pkg1 truck1 c1-l3)

    (fly-airplane plane2 c3-l1 c2-l1)

    (load-airplane pkg3 plane2 c2-l1)

    (load-airplane pkg4 plane2 c2-l1)

    (fly-airplane plane2 c2-l1 c3-l1)

    (unload-airplane pkg4 plane2 c3-l1)

    (load-truck pkg4 truck3 c3-l1)

    (drive-truck truck3 c3-l1 c3-l2 city3)

    (unload-truck pkg4 truck3 c3-l2)

    (fly-airplane plane2 c3-l1 c1-l1)

    (unload-airplane pkg3 plane2 c1-l1)

    (drive-truck truck1 c1-l3 c1-l1 city1)

    (load-truck pkg3 truck1 c1-l1)

    (unload-truck pkg2 truck1 c1-l1)

    (unload-truck pkg1 truck1 c1-l1)

    (drive-truck truck1 c1-l1 c1-l3 city1)

    (unload-truck pkg3 truck1 c1-l3)

    (load-airplane pkg2 plane2 c1-l1)

    (fly-airplane plane2 c1-l1 c2-l1)

    (unload-airplane pkg2 plane2 c2-l1)', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with LM-cut
    (admissible) completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()),
  seconds: 1.161}
problem: "(define (problem logistics)\n  (:domain logistics)\n  (:objects\n    truck1 truck2 truck3 -\
  \ truck\n    plane1 plane2 - airplane\n    pkg1 pkg2 pkg3 pkg4 - package\n    city1 city2 city3 - city\n\
  \    c1-l1 c2-l1 c3-l1 - airport\n    c1-l2 c1-l3 c2-l2 c2-l3 c3-l2 c3-l3 - location)\n  (:init\n  \
  \  (in-city c1-l1 city1)\n    (in-city c1-l2 city1)\n    (in-city c1-l3 city1)\n    (in-city c2-l1 city2)\n\
  \    (in-city c2-l2 city2)\n    (in-city c2-l3 city2)\n    (in-city c3-l1 city3)\n    (in-city c3-l2\
  \ city3)\n    (in-city c3-l3 city3)\n    (at truck1 c1-l3)\n    (at truck2 c2-l2)\n    (at truck3 c3-l1)\n\
  \    (at plane1 c3-l1)\n    (at plane2 c3-l1)\n    (at pkg1 c1-l3)\n    (at pkg2 c1-l3)\n    (at pkg3\
  \ c2-l3)\n    (at pkg4 c2-l1))\n  (:goal (and\n      (at pkg1 c1-l1)\n      (at pkg2 c2-l1)\n      (at\
  \ pkg3 c1-l3)\n      (at pkg4 c3-l2))))\n"
objects: 21
