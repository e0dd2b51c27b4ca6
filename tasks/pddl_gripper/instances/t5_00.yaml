task: pddl_gripper
id: t5_00
tier: 5
seed: 503101
reference: {answer: '(move room1 room3)

    (pick ball4 room3 left)

    (pick ball5 room3 right)

    (move room3 room2)

    (drop ball4 room2 left)

    (pick ball3 room2 left)

    (drop ball5 room2 right)

    (move room2 room3)

    (drop ball3 room3 left)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.605}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 - ball\n    left right - gripper)\n  (:init\n    (at-robby\
  \ room1)\n    (free left)\n    (free right)\n    (at ball1 room1)\n    (at ball2 room1)\n    (at ball3\
  \ room2)\n    (at ball4 room3)\n    (at ball5 room3)\n    (at ball6 room3))\n  (:goal (and\n      (at\
  \ ball1 room1)\n      (at ball2 room1)\n      (at ball3 room3)\n      (at ball4 room2)\n      (at ball5\
  \ room2)\n      (at ball6 room3))))\n"
objects: 12
