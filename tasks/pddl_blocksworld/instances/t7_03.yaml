task: pddl_blocksworld
id: t7_03
tier: 7
seed: 720254
reference: {answer: '(move h s3 d)

    (move a b s3)

    (move b c h)

    (move c e a)

    (move e s1 c)

    (move b h s1)

    (move h d b)

    (move e c h)

    (move d f c)

    (move e h d)

    (move f g h)

    (move g s2 e)

    (move f h g)

    (move h b f)

    (move b s1 s2)

    (move h f b)

    (move f g s1)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 6.611}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on c e)\n    (on b c)\n    (on a\
  \ b)\n    (clear a)\n    (on g s2)\n    (on f g)\n    (on d f)\n    (clear d)\n    (on h s3)\n    (clear\
  \ h))\n  (:goal (and\n      (on f s1)\n      (on b s2)\n      (on h b)\n      (on a s3)\n      (on c\
  \ a)\n      (on d c)\n      (on e d)\n      (on g e))))\n"
objects: 11
