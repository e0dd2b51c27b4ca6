task: pddl_gripper
id: t5_04
tier: 5
seed: 503105
reference: {answer: '(pick ball2 room2 left)

    (move room2 room3)

    (pick ball5 room3 right)

    (move room3 room4)

    (drop ball5 room4 right)

    (move room4 room1)

    (drop ball2 room1 left)

    (move room1 room2)

    (pick ball1 room2 left)

    (pick ball4 room2 right)

    (move room2 room1)

    (drop ball1 room1 left)

    (drop ball4 room1 right)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.387}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 - ball\n    left right - gripper)\n  (:init\n    (at-robby\
  \ room2)\n    (free left)\n    (free right)\n    (at ball1 room2)\n    (at ball2 room2)\n    (at ball3\
  \ room3)\n    (at ball4 room2)\n    (at ball5 room3)\n    (at ball6 room1))\n  (:goal (and\n      (at\
  \ ball1 room1)\n      (at ball2 room1)\n      (at ball3 room3)\n      (at ball4 room1)\n      (at ball5\
  \ room4)\n      (at ball6 room1))))\n"
objects: 12
