task: pddl_blocksworld
id: t8_00
tier: 8
seed: 820251
reference: {answer: '(move d s1 f)

    (move g c d)

    (move c h s1)

    (move e s3 c)

    (move h a e)

    (move a s2 s3)

    (move g d s2)

    (move h e g)

    (move d f h)

    (move f b e)

    (move b s4 a)

    (move d h b)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.073}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on d s1)\n    (clear d)\n    (on a s2)\n    (on\
  \ h a)\n    (on c h)\n    (on g c)\n    (clear g)\n    (on e s3)\n    (clear e)\n    (on b s4)\n   \
  \ (on f b)\n    (clear f))\n  (:goal (and\n      (on c s1)\n      (on e c)\n      (on f e)\n      (on\
  \ g s2)\n      (on h g)\n      (on a s3)\n      (on b a)\n      (on d b)\n      (clear s4))))\n"
objects: 12
