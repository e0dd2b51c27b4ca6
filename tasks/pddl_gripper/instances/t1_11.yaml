task: pddl_gripper
id: t1_11
tier: 1
seed: 103128
reference: {answer: '(pick ball2 room2 left)

    (move room2 room1)

    (drop ball2 room1 left)', cost: 3.0, lower_bound: 3.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.249}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 - room\n    ball1\
  \ ball2 - ball\n    left right - gripper)\n  (:init\n    (at-robby room2)\n    (free left)\n    (free\
  \ right)\n    (at ball1 room1)\n    (at ball2 room2))\n  (:goal (and\n      (at ball1 room1)\n     \
  \ (at ball2 room1))))\n"
objects: 6
