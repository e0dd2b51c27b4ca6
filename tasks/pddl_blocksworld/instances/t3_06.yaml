task: pddl_blocksworld
id: t3_06
tier: 3
seed: 320257
reference: {answer: '(move a s1 d)

    (move c s3 s1)

    (move a d c)

    (move d b a)

    (move b e s3)

    (move d a b)

    (move e f d)

    (move f s2 e)

    (move a c s2)

    (move f e c)

    (move e d a)

    (move f c e)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.666}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on f s2)\n    (on e f)\n\
  \    (on b e)\n    (on d b)\n    (clear d)\n    (on c s3)\n    (clear c))\n  (:goal (and\n      (on\
  \ c s1)\n      (on a s2)\n      (on e a)\n      (on f e)\n      (on b s3)\n      (on d b))))\n"
objects: 9
