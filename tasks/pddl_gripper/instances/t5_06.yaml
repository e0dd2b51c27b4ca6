task: pddl_gripper
id: t5_06
tier: 5
seed: 503107
reference: {answer: '(move room2 room1)

    (pick ball2 room1 left)

    (pick ball3 room1 right)

    (move room1 room3)

    (drop ball3 room3 right)

    (pick ball6 room3 right)

    (move room3 room4)

    (drop ball2 room4 left)

    (drop ball6 room4 right)

    (move room4 room1)

    (pick ball4 room1 left)

    (move room1 room4)

    (drop ball4 room4 left)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.674}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 - ball\n    left right - gripper)\n  (:init\n    (at-robby\
  \ room2)\n    (free left)\n    (free right)\n    (at ball1 room1)\n    (at ball2 room1)\n    (at ball3\
  \ room1)\n    (at ball4 room1)\n    (at ball5 room4)\n    (at ball6 room3))\n  (:goal (and\n      (at\
  \ ball1 room1)\n      (at ball2 room4)\n      (at ball3 room3)\n      (at ball4 room4)\n      (at ball5\
  \ room4)\n      (at ball6 room4))))\n"
objects: 12
