task: pddl_blocksworld
id: t2_06
tier: 2
seed: 220257
reference: {answer: '(move a s2 s4)

    (move d b a)

    (move b s3 s2)

    (move d a b)

    (move e c s3)

    (move c s1 d)

    (move a s4 s1)

    (move c d a)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.813}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on e c)\n    (clear e)\n    (on a s2)\n\
  \    (clear a)\n    (on b s3)\n    (on d b)\n    (clear d)\n    (clear s4))\n  (:goal (and\n      (on\
  \ a s1)\n      (on c a)\n      (on b s2)\n      (on d b)\n      (on e s3)\n      (clear s4))))\n"
objects: 9
