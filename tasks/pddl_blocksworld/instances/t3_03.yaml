task: pddl_blocksworld
id: t3_03
tier: 3
seed: 320254
reference: {answer: '(move d a c)

    (move a s2 b)

    (move d c a)

    (move c e s2)

    (move d a c)

    (move e f d)

    (move f s1 e)

    (move a b s1)

    (move b s3 a)

    (move f e s3)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.62}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on e f)\n    (on c e)\n    (clear c)\n\
  \    (on a s2)\n    (on d a)\n    (clear d)\n    (on b s3)\n    (clear b))\n  (:goal (and\n      (on\
  \ a s1)\n      (on b a)\n      (on c s2)\n      (on d c)\n      (on e d)\n      (on f s3))))\n"
objects: 9
