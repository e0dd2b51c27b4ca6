task: pddl_gripper
id: t5_17
tier: 5
seed: 503118
reference: {answer: '(pick ball2 room2 left)

    (move room2 room3)

    (pick ball6 room3 right)

    (move room3 room4)

    (drop ball2 room4 left)

    (pick ball4 room4 left)

    (drop ball6 room4 right)

    (move room4 room3)

    (pick ball5 room3 right)

    (move room3 room1)

    (drop ball4 room1 left)

    (drop ball5 room1 right)

    (move room1 room3)

    (pick ball1 room3 left)

    (pick ball3 room3 right)

    (move room3 room2)

    (drop ball1 room2 left)

    (drop ball3 room2 right)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.495}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 - ball\n    left right - gripper)\n  (:init\n    (at-robby\
  \ room2)\n    (free left)\n    (free right)\n    (at ball1 room3)\n    (at ball2 room2)\n    (at ball3\
  \ room3)\n    (at ball4 room4)\n    (at ball5 room3)\n    (at ball6 room3))\n  (:goal (and\n      (at\
  \ ball1 room2)\n      (at ball2 room4)\n      (at ball3 room2)\n      (at ball4 room1)\n      (at ball5\
  \ room1)\n      (at ball6 room4))))\n"
objects: 12
