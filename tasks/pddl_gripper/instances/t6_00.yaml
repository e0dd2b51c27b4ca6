task: pddl_gripper
id: t6_00
tier: 6
seed: 603101
reference: {answer: '(pick ball3 room2 left)

    (pick ball6 room2 right)

    (move room2 room3)

    (drop ball3 room3 left)

    (pick ball8 room3 left)

    (move room3 room2)

    (drop ball8 room2 left)

    (move room2 room4)

    (pick ball1 room4 left)

    (drop ball6 room4 right)

    (pick ball4 room4 right)

    (move room4 room1)

    (drop ball1 room1 left)

    (pick ball5 room1 left)

    (drop ball4 room1 right)

    (move room1 room3)

    (drop ball5 room3 left)

    (pick ball2 room3 left)

    (move room3 room1)

    (drop ball2 room1 left)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.619}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 - ball\n    left right - gripper)\n  (:init\n \
  \   (at-robby room2)\n    (free left)\n    (free right)\n    (at ball1 room4)\n    (at ball2 room3)\n\
  \    (at ball3 room2)\n    (at ball4 room4)\n    (at ball5 room1)\n    (at ball6 room2)\n    (at ball7\
  \ room1)\n    (at ball8 room3))\n  (:goal (and\n      (at ball1 room1)\n      (at ball2 room1)\n   \
  \   (at ball3 room3)\n      (at ball4 room1)\n      (at ball5 room3)\n      (at ball6 room4)\n     \
  \ (at ball7 room1)\n      (at ball8 room2))))\n"
objects: 14
