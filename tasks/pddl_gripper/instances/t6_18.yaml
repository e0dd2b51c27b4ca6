task: pddl_gripper
id: t6_18
tier: 6
seed: 603119
reference: {answer: '(pick ball7 room3 left)

    (move room3 room2)

    (pick ball2 room2 right)

    (move room2 room1)

    (drop ball7 room1 left)

    (pick ball3 room1 left)

    (drop ball2 room1 right)

    (move room1 room4)

    (drop ball3 room4 left)

    (pick ball1 room4 left)

    (pick ball4 room4 right)

    (move room4 room2)

    (drop ball1 room2 left)

    (pick ball5 room2 left)

    (move room2 room1)

    (drop ball5 room1 left)

    (drop ball4 room1 right)

    (move room1 room4)

    (pick ball6 room4 left)

    (pick ball8 room4 right)

    (move room4 room1)

    (drop ball6 room1 left)

    (drop ball8 room1 right)', cost: 23.0, lower_bound: 23.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.372}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 - ball\n    left right - gripper)\n  (:init\n \
  \   (at-robby room3)\n    (free left)\n    (free right)\n    (at ball1 room4)\n    (at ball2 room2)\n\
  \    (at ball3 room1)\n    (at ball4 room4)\n    (at ball5 room2)\n    (at ball6 room4)\n    (at ball7\
  \ room3)\n    (at ball8 room4))\n  (:goal (and\n      (at ball1 room2)\n      (at ball2 room1)\n   \
  \   (at ball3 room4)\n      (at ball4 room1)\n      (at ball5 room1)\n      (at ball6 room1)\n     \
  \ (at ball7 room1)\n      (at ball8 room1))))\n"
objects: 14
