task: pddl_gripper
id: t7_06
tier: 7
seed: 703107
reference: {answer: '(move room4 room1)

    (pick ball2 room1 left)

    (pick ball3 room1 right)

    (move room1 room3)

    (drop ball2 room3 left)

    (pick ball8 room3 left)

    (drop ball3 room3 right)

    (move room3 room1)

    (pick ball5 room1 right)

    (move room1 room2)

    (drop ball8 room2 left)

    (pick ball7 room2 left)

    (drop ball5 room2 right)

    (move room2 room1)

    (pick ball6 room1 right)

    (move room1 room2)

    (move room2 room4)

    (drop ball6 room4 right)

    (pick ball1 room4 right)

    (move room4 room5)

    (drop ball1 room5 right)

    (move room5 room2)

    (move room2 room3)

    (drop ball7 room3 left)

    (pick ball9 room3 left)

    (move room3 room2)

    (move room2 room4)

    (drop ball9 room4 left)

    (pick ball4 room4 left)

    (move room4 room2)

    (drop ball4 room2 left)', cost: 31.0, lower_bound: 26.0, bound_method: largest f-value of A* with
    LM-cut (admissible) within its budget, proven: false, solver: fast-downward lama-first, seconds: 5.986}
problem: "(define (problem gripper)\n  (:domain gripper)\n  (:objects\n    room1 room2 room3 room4 room5\
  \ - room\n    ball1 ball2 ball3 ball4 ball5 ball6 ball7 ball8 ball9 - ball\n    left right - gripper)\n\
  \  (:init\n    (at-robby room4)\n    (free left)\n    (free right)\n    (at ball1 room4)\n    (at ball2\
  \ room1)\n    (at ball3 room1)\n    (at ball4 room4)\n    (at ball5 room1)\n    (at ball6 room1)\n \
  \   (at ball7 room2)\n    (at ball8 room3)\n    (at ball9 room3))\n  (:goal (and\n      (at ball1 room5)\n\
  \      (at ball2 room3)\n      (at ball3 room3)\n      (at ball4 room2)\n      (at ball5 room2)\n  \
  \    (at ball6 room4)\n      (at ball7 room3)\n      (at ball8 room2)\n      (at ball9 room4))))\n"
objects: 16
