task: pddl_gripper
id: t7_11
tier: 7
seed: 703112
reference: {answer: '(pick ball1 room5 left)

    (move room5 room4)

    (pick ball5 room4 right)

    (move room4 room3)

    (drop ball5 room3 right)

    (pick ball6 room3 right)

    (move room3 room2)

    (drop ball1 room2 left)

    (pick ball4 room2 left)

    (drop ball6 room2 right)

    (pick ball7 room2 right)

    (move room2 room5)

    (drop ball4 room5 left)

    (pick ball3 room5 left)

    (move room5 room3)

    (drop ball3 room3 left)

    (drop ball7 room3 right)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.552}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 room5\
  \ - room\n    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 ball9 - ball\n    left right - gripper)\n\
  \  (:init\n    (at-robby room5)\n    (free left)\n    (free right)\n    (at ball1 room5)\n    (at ball2\
  \ room4)\n    (at ball3 room5)\n    (at ball4 room2)\n    (at ball5 room4)\n    (at ball6 room3)\n \
  \   (at ball7 room2)\n    (at ball8 room1)\n    (at ball9 room1))\n  (:goal (and\n      (at ball1 room2)\n\
  \      (at ball2 room4)\n      (at ball3 room3)\n      (at ball4 room5)\n      (at ball5 room3)\n  \
  \    (at ball6 room2)\n      (at ball7 room3)\n      (at ball8 room1)\n      (at ball9 room1))))\n"
objects: 16
