task: pddl_blocksworld
id: t7_07
tier: 7
seed: 720258
reference: {answer: '(move a c f)

    (move c e d)

    (move e h c)

    (move h s1 e)

    (move a f s1)

    (move f b a)

    (move b g h)

    (move g s3 f)

    (move b h s3)

    (move h e g)

    (move e c h)

    (move b s3 e)

    (move c d s3)

    (move d s2 c)

    (move b e s2)

    (move e h b)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.451}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on h s1)\n    (on e h)\n    (on c e)\n    (on a\
  \ c)\n    (clear a)\n    (on d s2)\n    (clear d)\n    (on g s3)\n    (on b g)\n    (on f b)\n    (clear\
  \ f))\n  (:goal (and\n      (on a s1)\n      (on f a)\n      (on g f)\n      (on h g)\n      (on b s2)\n\
  \      (on e b)\n      (on c s3)\n      (on d c))))\n"
objects: 11
