task: pddl_gripper
id: t6_07
tier: 6
seed: 603108
reference: {answer: '(move room4 room1)

    (pick ball5 room1 left)

    (pick ball7 room1 right)

    (move room1 room2)

    (drop ball5 room2 left)

    (move room2 room3)

    (pick ball4 room3 left)

    (drop ball7 room3 right)

    (move room3 room4)

    (drop ball4 room4 left)

    (move room4 room1)

    (pick ball6 room1 left)

    (pick ball8 room1 right)

    (move room1 room4)

    (drop ball6 room4 left)

    (drop ball8 room4 right)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.475}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 - ball\n    left right - gripper)\n  (:init\n \
  \   (at-robby room4)\n    (free left)\n    (free right)\n    (at ball1 room1)\n    (at ball2 room2)\n\
  \    (at ball3 room1)\n    (at ball4 room3)\n    (at ball5 room1)\n    (at ball6 room1)\n    (at ball7\
  \ room1)\n    (at ball8 room1))\n  (:goal (and\n      (at ball1 room1)\n      (at ball2 room2)\n   \
  \   (at ball3 room1)\n      (at ball4 room4)\n      (at ball5 room2)\n      (at ball6 room4)\n     \
  \ (at ball7 room3)\n      (at ball8 room4))))\n"
objects: 14
