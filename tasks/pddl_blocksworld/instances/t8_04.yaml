task: pddl_blocksworld
id: t8_04
tier: 8
seed: 820255
reference: {answer: '(move a d s2)

    (move e c h)

    (move c f a)

    (move f s3 c)

    (move d s1 s3)

    (move e h d)

    (move h b e)

    (move b g s1)

    (move f c b)

    (move g s4 f)

    (move h e g)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.823}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on d s1)\n    (on a d)\n    (clear a)\n    (clear\
  \ s2)\n    (on f s3)\n    (on c f)\n    (on e c)\n    (clear e)\n    (on g s4)\n    (on b g)\n    (on\
  \ h b)\n    (clear h))\n  (:goal (and\n      (on b s1)\n      (on f b)\n      (on g f)\n      (on h\
  \ g)\n      (on a s2)\n      (on c a)\n      (on d s3)\n      (on e d)\n      (clear s4))))\n"
objects: 12
