task: pddl_blocksworld
id: t6_02
tier: 6
seed: 620253
reference: {answer: '(move e c s2)

    (move a s1 d)

    (move c b e)

    (move b g c)

    (move g s3 s1)

    (move a d s3)

    (move b c a)

    (move c e b)

    (move d f c)

    (move e s2 d)

    (move f s4 e)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.383}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (clear s2)\n    (on\
  \ g s3)\n    (on b g)\n    (on c b)\n    (on e c)\n    (clear e)\n    (on f s4)\n    (on d f)\n    (clear\
  \ d))\n  (:goal (and\n      (on g s1)\n      (clear s2)\n      (on a s3)\n      (on b a)\n      (on\
  \ c b)\n      (on d c)\n      (on e d)\n      (on f e)\n      (clear s4))))\n"
objects: 11
