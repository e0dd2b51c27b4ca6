task: pddl_hanoi
id: t7_04
tier: 7
seed: 703405
reference: {answer: '(move d1 d4 d3)

    (move d2 peg3 d4)

    (move d1 d3 d2)

    (move d3 d6 peg3)

    (move d1 d2 d6)

    (move d2 d4 d3)

    (move d1 d6 d2)

    (move d4 d5 d6)

    (move d1 d2 d4)

    (move d2 d3 d5)

    (move d1 d4 d2)

    (move d3 peg3 d4)

    (move d1 d2 peg3)

    (move d2 d5 d3)

    (move d1 peg3 d2)

    (move d5 peg1 peg3)

    (move d1 d2 peg1)

    (move d2 d3 d5)

    (move d1 peg1 d2)

    (move d3 d4 peg1)

    (move d1 d2 d4)

    (move d2 d5 d3)

    (move d1 d4 d2)

    (move d4 d6 d5)

    (move d1 d2 d4)

    (move d2 d3 d6)

    (move d1 d4 d3)', cost: 27.0, lower_bound: 27.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.57}
problem: "(define (problem hanoi)\n  (:domain hanoi)\n  (:objects\n    d1 d2 d3 d4 d5 d6 - disc\n    peg1\
  \ peg2 peg3 - peg)\n  (:init\n    (on d5 peg1)\n    (on d4 d5)\n    (on d1 d4)\n    (clear d1)\n   \
  \ (on d6 peg2)\n    (on d3 d6)\n    (clear d3)\n    (on d2 peg3)\n    (clear d2)\n    (smaller d1 peg1)\n\
  \    (smaller d1 peg2)\n    (smaller d1 peg3)\n    (smaller d2 peg1)\n    (smaller d2 peg2)\n    (smaller\
  \ d2 peg3)\n    (smaller d3 peg1)\n    (smaller d3 peg2)\n    (smaller d3 peg3)\n    (smaller d4 peg1)\n\
  \    (smaller d4 peg2)\n    (smaller d4 peg3)\n    (smaller d5 peg1)\n    (smaller d5 peg2)\n    (smaller\
  \ d5 peg3)\n    (smaller d6 peg1)\n    (smaller d6 peg2)\n    (smaller d6 peg3)\n    (smaller d1 d2)\n\
  \    (smaller d1 d3)\n    (smaller d1 d4)\n    (smaller d1 d5)\n    (smaller d1 d6)\n    (smaller d2\
  \ d3)\n    (smaller d2 d4)\n    (smaller d2 d5)\n    (smaller d2 d6)\n    (smaller d3 d4)\n    (smaller\
  \ d3 d5)\n    (smaller d3 d6)\n    (smaller d4 d5)\n    (smaller d4 d6)\n    (smaller d5 d6))\n  (:goal\
  \ (and\n      (on d3 peg1)\n      (on d1 d3)\n      (on d6 peg2)\n      (on d2 d6)\n      (on d5 peg3)\n\
  \      (on d4 d5))))\n"
objects: 9
