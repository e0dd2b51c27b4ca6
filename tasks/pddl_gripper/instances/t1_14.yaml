task: pddl_gripper
id: t1_14
tier: 1
seed: 103137
reference: {answer: '(move room1 room2)

    (pick ball1 room2 left)

    (move room2 room1)

    (drop ball1 room1 left)', cost: 4.0, lower_bound: 4.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.322}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 - room\n    ball1\
  \ ball2 - ball\n    left right - gripper)\n  (:init\n    (at-robby room1)\n    (free left)\n    (free\
  \ right)\n    (at ball1 room2)\n    (at ball2 room2))\n  (:goal (and\n      (at ball1 room1)\n     \
  \ (at ball2 room2))))\n"
objects: 6
