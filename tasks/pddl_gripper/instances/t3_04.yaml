task: pddl_gripper
id: t3_04
tier: 3
seed: 303105
reference: {answer: '(move room2 room1)

    (pick ball1 room1 left)

    (pick ball2 room1 right)

    (move room1 room2)

    (drop ball2 room2 right)

    (pick ball3 room2 right)

    (move room2 room3)

    (drop ball1 room3 left)

    (move room3 room1)

    (pick ball4 room1 left)

    (move room1 room3)

    (drop ball4 room3 left)

    (drop ball3 room3 right)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.594}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 - room\n\
  \    ball1 ball2 ball3 ball4 - ball\n    left right - gripper)\n  (:init\n    (at-robby room2)\n   \
  \ (free left)\n    (free right)\n    (at ball1 room1)\n    (at ball2 room1)\n    (at ball3 room2)\n\
  \    (at ball4 room1))\n  (:goal (and\n      (at ball1 room3)\n      (at ball2 room2)\n      (at ball3\
  \ room3)\n      (at ball4 room3))))\n"
objects: 9
