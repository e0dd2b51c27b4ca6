task: pddl_gripper
id: t7_16
tier: 7
seed: 703117
reference: {answer: '(move room1 room2)

    (pick ball4 room2 left)

    (pick ball6 room2 right)

    (move room2 room3)

    (drop ball4 room3 left)

    (pick ball2 room3 left)

    (move room3 room1)

    (drop ball2 room1 left)

    (pick ball7 room1 left)

    (drop ball6 room1 right)

    (move room1 room5)

    (drop ball7 room5 left)

    (pick ball1 room5 left)

    (pick ball3 room5 right)

    (move room5 room1)

    (drop ball3 room1 right)

    (move room1 room4)

    (drop ball1 room4 left)

    (pick ball9 room4 left)

    (move room4 room5)

    (drop ball9 room5 left)', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.697}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 room5\
  \ - room\n    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 ball9 - ball\n    left right - gripper)\n\
  \  (:init\n    (at-robby room1)\n    (free left)\n    (free right)\n    (at ball1 room5)\n    (at ball2\
  \ room3)\n    (at ball3 room5)\n    (at ball4 room2)\n    (at ball5 room5)\n    (at ball6 room2)\n \
  \   (at ball7 room1)\n    (at ball8 room5)\n    (at ball9 room4))\n  (:goal (and\n      (at ball1 room4)\n\
  \      (at ball2 room1)\n      (at ball3 room1)\n      (at ball4 room3)\n      (at ball5 room5)\n  \
  \    (at ball6 room1)\n      (at ball7 room5)\n      (at ball8 room5)\n      (at ball9 room5))))\n"
objects: 16
