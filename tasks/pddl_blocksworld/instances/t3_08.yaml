task: pddl_blocksworld
id: t3_08
tier: 3
seed: 320259
reference: {answer: '(move d s2 c)

    (move a f s2)

    (move d c f)

    (move c b d)

    (move b e a)

    (move c d b)

    (move e s3 c)

    (move d f e)

    (move f s1 s3)

    (move d e s1)

    (move e c d)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.965}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on a f)\n    (clear a)\n    (on d s2)\n\
  \    (clear d)\n    (on e s3)\n    (on b e)\n    (on c b)\n    (clear c))\n  (:goal (and\n      (on\
  \ d s1)\n      (on e d)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on f s3))))\n"
objects: 9
