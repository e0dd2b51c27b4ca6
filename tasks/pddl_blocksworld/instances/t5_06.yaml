task: pddl_blocksworld
id: t5_06
tier: 5
seed: 520257
reference: {answer: '(move g e d)

    (move e a g)

    (move b s1 e)

    (move a c s1)

    (move b e a)

    (move e g c)

    (move g d e)

    (move d f b)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.645}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on c s2)\n    (on a\
  \ c)\n    (on e a)\n    (on g e)\n    (clear g)\n    (on f s3)\n    (on d f)\n    (clear d))\n  (:goal\
  \ (and\n      (on a s1)\n      (on b a)\n      (on d b)\n      (on c s2)\n      (on e c)\n      (on\
  \ g e)\n      (on f s3))))\n"
objects: 10
