task: pddl_gripper
id: t3_05
tier: 3
seed: 303106
reference: {answer: '(move room1 room2)

    (pick ball3 room2 left)

    (pick ball4 room2 right)

    (move room2 room1)

    (drop ball3 room1 left)

    (move room1 room3)

    (pick ball2 room3 left)

    (drop ball4 room3 right)

    (move room3 room2)

    (drop ball2 room2 left)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.556}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 - room\n\
  \    ball1 ball2 ball3 ball4 - ball\n    left right - gripper)\n  (:init\n    (at-robby room1)\n   \
  \ (free left)\n    (free right)\n    (at ball1 room2)\n    (at ball2 room3)\n    (at ball3 room2)\n\
  \    (at ball4 room2))\n  (:goal (and\n      (at ball1 room2)\n      (at ball2 room2)\n      (at ball3\
  \ room1)\n      (at ball4 room3))))\n"
objects: 9
