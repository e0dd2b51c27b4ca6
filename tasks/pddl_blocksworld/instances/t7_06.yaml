task: pddl_blocksworld
id: t7_06
tier: 7
seed: 720257
reference: {answer: '(move b d h)

    (move d f e)

    (move f s3 d)

    (move b h s3)

    (move f d b)

    (move h g f)

    (move g a h)

    (move d e g)

    (move a s1 d)

    (move e c s1)

    (move c s2 e)

    (move a d s2)

    (move c e a)

    (move d g c)

    (move g h d)

    (move h f g)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 4.612}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (on g a)\n    (on h g)\n    (clear\
  \ h)\n    (on c s2)\n    (on e c)\n    (clear e)\n    (on f s3)\n    (on d f)\n    (on b d)\n    (clear\
  \ b))\n  (:goal (and\n      (on e s1)\n      (on a s2)\n      (on c a)\n      (on d c)\n      (on g\
  \ d)\n      (on h g)\n      (on b s3)\n      (on f b))))\n"
objects: 11
