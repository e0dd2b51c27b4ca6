task: pddl_gripper
id: t5_12
tier: 5
seed: 503113
reference: {answer: '(pick ball3 room1 left)

    (move room1 room4)

    (drop ball3 room4 left)

    (pick ball1 room4 left)

    (pick ball6 room4 right)

    (move room4 room3)

    (drop ball1 room3 left)

    (move room3 room1)

    (pick ball2 room1 left)

    (drop ball6 room1 right)

    (pick ball4 room1 right)

    (move room1 room3)

    (drop ball2 room3 left)

    (drop ball4 room3 right)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.801}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 - ball\n    left right - gripper)\n  (:init\n    (at-robby\
  \ room1)\n    (free left)\n    (free right)\n    (at ball1 room4)\n    (at ball2 room1)\n    (at ball3\
  \ room1)\n    (at ball4 room1)\n    (at ball5 room4)\n    (at ball6 room4))\n  (:goal (and\n      (at\
  \ ball1 room3)\n      (at ball2 room3)\n      (at ball3 room4)\n      (at ball4 room3)\n      (at ball5\
  \ room4)\n      (at ball6 room1))))\n"
objects: 12
