task: pddl_blocksworld
id: t3_01
tier: 3
seed: 320252
reference: {answer: '(move b a d)

    (move a c s1)

    (move b d a)

    (move d e c)

    (move b a d)

    (move e f a)

    (move f s3 e)

    (move b d s3)

    (move f e b)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.887}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (clear s1)\n    (on c s2)\n    (on a c)\n    (on b a)\n\
  \    (clear b)\n    (on f s3)\n    (on e f)\n    (on d e)\n    (clear d))\n  (:goal (and\n      (on\
  \ a s1)\n      (on e a)\n      (on c s2)\n      (on d c)\n      (on b s3)\n      (on f b))))\n"
objects: 9
