task: pddl_blocksworld
id: t6_07
tier: 6
seed: 620258
reference: {answer: '(move g s2 a)

    (move f b d)

    (move b e s2)

    (move f d b)

    (move e s1 f)

    (move d c s1)

    (move g a d)

    (move c s3 e)

    (move a s4 s3)

    (move c e a)

    (move e f c)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.099}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (on b e)\n    (on f b)\n    (clear\
  \ f)\n    (on g s2)\n    (clear g)\n    (on c s3)\n    (on d c)\n    (clear d)\n    (on a s4)\n    (clear\
  \ a))\n  (:goal (and\n      (on d s1)\n      (on g d)\n      (on b s2)\n      (on f b)\n      (on a\
  \ s3)\n      (on c a)\n      (on e c)\n      (clear s4))))\n"
objects: 11
