task: pddl_gripper
id: t7_01
tier: 7
seed: 703102
reference: {answer: '(pick ball1 room3 left)

    (move room3 room5)

    (drop ball1 room5 left)

    (pick ball6 room5 left)

    (pick ball8 room5 right)

    (move room5 room2)

    (drop ball8 room2 right)

    (pick ball9 room2 right)

    (move room2 room4)

    (drop ball6 room4 left)

    (pick ball4 room4 left)

    (drop ball9 room4 right)

    (move room4 room2)

    (drop ball4 room2 left)

    (pick ball2 room2 left)

    (pick ball5 room2 right)

    (move room2 room5)

    (drop ball2 room5 left)

    (drop ball5 room5 right)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.605}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 room5\
  \ - room\n    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 ball9 - ball\n    left right - gripper)\n\
  \  (:init\n    (at-robby room3)\n    (free left)\n    (free right)\n    (at ball1 room3)\n    (at ball2\
  \ room2)\n    (at ball3 room1)\n    (at ball4 room4)\n    (at ball5 room2)\n    (at ball6 room5)\n \
  \   (at ball7 room2)\n    (at ball8 room5)\n    (at ball9 room2))\n  (:goal (and\n      (at ball1 room5)\n\
  \      (at ball2 room5)\n      (at ball3 room1)\n      (at ball4 room2)\n      (at ball5 room5)\n  \
  \    (at ball6 room4)\n      (at ball7 room2)\n      (at ball8 room2)\n      (at ball9 room4))))\n"
objects: 16
