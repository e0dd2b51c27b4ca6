task: pddl_gripper
id: t1_16
tier: 1
seed: 103147
reference: {answer: '(pick ball1 room1 left)

    (move room1 room2)

    (drop ball1 room2 left)', cost: 3.0, lower_bound: 3.0, bound_method: 'A* with LM-cut (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.381}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 - room\n    ball1\
  \ ball2 - ball\n    left right - gripper)\n  (:init\n    (at-robby room1)\n    (free left)\n    (free\
  \ right)\n    (at ball1 room1)\n    (at ball2 room1))\n  (:goal (and\n      (at ball1 room2)\n     \
  \ (at ball2 room1))))\n"
objects: 6
