task: pddl_blocksworld
id: t5_02
tier: 5
seed: 520253
reference: {answer: '(move g e d)

    (move e s1 g)

    (move b c e)

    (move c a b)

    (move a s3 s1)

    (move c b s3)

    (move b e a)

    (move c s3 b)

    (move e g c)

    (move g d e)

    (move d f s3)

    (move g e d)

    (move f s2 e)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.007}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on g e)\n    (clear g)\n    (on f s2)\n\
  \    (on d f)\n    (clear d)\n    (on a s3)\n    (on c a)\n    (on b c)\n    (clear b))\n  (:goal (and\n\
  \      (on a s1)\n      (on b a)\n      (on c b)\n      (on e c)\n      (on f e)\n      (clear s2)\n\
  \      (on d s3)\n      (on g d))))\n"
objects: 10
