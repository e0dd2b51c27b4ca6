task: pddl_gripper
id: t2_09
tier: 2
seed: 203110
reference: {answer: '(pick ball4 room1 left)

    (move room1 room2)

    (drop ball4 room2 left)

    (pick ball1 room2 left)

    (pick ball2 room2 right)

    (move room2 room1)

    (drop ball1 room1 left)

    (drop ball2 room1 right)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.416}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 - room\n    ball1\
  \ ball2 ball3 ball4 - ball\n    left right - gripper)\n  (:init\n    (at-robby room1)\n    (free left)\n\
  \    (free right)\n    (at ball1 room2)\n    (at ball2 room2)\n    (at ball3 room1)\n    (at ball4 room1))\n\
  \  (:goal (and\n      (at ball1 room1)\n      (at ball2 room1)\n      (at ball3 room1)\n      (at ball4\
  \ room2))))\n"
objects: 8
