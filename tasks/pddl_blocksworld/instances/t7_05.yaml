task: pddl_blocksworld
id: t7_05
tier: 7
seed: 720256
reference: {answer: '(move d s2 e)

    (move g b s2)

    (move b f d)

    (move f h b)

    (move h a f)

    (move g s2 h)

    (move a c s2)

    (move c s1 a)

    (move g h s1)

    (move h f g)

    (move f b h)

    (move c a f)

    (move b d a)

    (move c f b)

    (move d e c)

    (move e s3 d)

    (move f h s3)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 3.206}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (on a c)\n    (on h a)\n    (on f\
  \ h)\n    (on b f)\n    (on g b)\n    (clear g)\n    (on d s2)\n    (clear d)\n    (on e s3)\n    (clear\
  \ e))\n  (:goal (and\n      (on g s1)\n      (on h g)\n      (on a s2)\n      (on b a)\n      (on c\
  \ b)\n      (on d c)\n      (on e d)\n      (on f s3))))\n"
objects: 11
