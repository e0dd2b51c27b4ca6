task: pddl_gripper
id: t6_10
tier: 6
seed: 603111
reference: {answer: '(move room1 room3)

    (pick ball1 room3 left)

    (move room3 room4)

    (drop ball1 room4 left)

    (pick ball2 room4 left)

    (pick ball7 room4 right)

    (move room4 room2)

    (drop ball2 room2 left)

    (pick ball3 room2 left)

    (drop ball7 room2 right)

    (move room2 room4)

    (drop ball3 room4 left)

    (pick ball6 room4 left)

    (move room4 room1)

    (drop ball6 room1 left)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.433}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 - room\n\
  \    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 - ball\n    left right - gripper)\n  (:init\n \
  \   (at-robby room1)\n    (free left)\n    (free right)\n    (at ball1 room3)\n    (at ball2 room4)\n\
  \    (at ball3 room2)\n    (at ball4 room1)\n    (at ball5 room2)\n    (at ball6 room4)\n    (at ball7\
  \ room4)\n    (at ball8 room2))\n  (:goal (and\n      (at ball1 room4)\n      (at ball2 room2)\n   \
  \   (at ball3 room4)\n      (at ball4 room1)\n      (at ball5 room2)\n      (at ball6 room1)\n     \
  \ (at ball7 room2)\n      (at ball8 room2))))\n"
objects: 14
