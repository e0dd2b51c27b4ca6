task: pddl_gripper
id: t4_17
tier: 4
seed: 403118
reference: {answer: '(pick ball6 room2 left)

    (move room2 room1)

    (drop ball6 room1 left)

    (pick ball2 room1 left)

    (pick ball4 room1 right)

    (move room1 room3)

    (drop ball2 room3 left)

    (pick ball3 room3 left)

    (drop ball4 room3 right)

    (move room3 room1)

    (pick ball5 room1 right)

    (move room1 room2)

    (drop ball3 room2 left)

    (move room2 room3)

    (drop ball5 room3 right)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.648}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 - ball\n    left right - gripper)\n  (:init\n    (at-robby\
  \ room2)\n    (free left)\n    (free right)\n    (at ball1 room3)\n    (at ball2 room1)\n    (at ball3\
  \ room3)\n    (at ball4 room1)\n    (at ball5 room1)\n    (at ball6 room2))\n  (:goal (and\n      (at\
  \ ball1 room3)\n      (at ball2 room3)\n      (at ball3 room2)\n      (at ball4 room3)\n      (at ball5\
  \ room3)\n      (at ball6 room1))))\n"
objects: 11
