task: pddl_blocksworld
id: t3_00
tier: 3
seed: 320251
reference: {answer: '(move e a s3)

    (move d c e)

    (move c f d)

    (move a s2 c)

    (move f b s2)

    (move b s1 f)

    (move a c s1)

    (move b f a)

    (move c d b)

    (move d e c)

    (move f s2 d)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.803}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on f b)\n    (on c f)\n    (on d c)\n\
  \    (clear d)\n    (on a s2)\n    (on e a)\n    (clear e)\n    (clear s3))\n  (:goal (and\n      (on\
  \ a s1)\n      (on b a)\n      (on c b)\n      (on d c)\n      (on f d)\n      (clear s2)\n      (on\
  \ e s3))))\n"
objects: 9
