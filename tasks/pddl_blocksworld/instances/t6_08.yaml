task: pddl_blocksworld
id: t6_08
tier: 6
seed: 620259
reference: {answer: '(move e s1 a)

    (move d c s1)

    (move e a d)

    (move g b e)

    (move b s3 g)

    (move a f s3)

    (move f s2 a)

    (move b g s2)

    (move c s4 b)

    (move f a c)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.806}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (clear e)\n    (on f s2)\n    (on\
  \ a f)\n    (clear a)\n    (on b s3)\n    (on g b)\n    (clear g)\n    (on c s4)\n    (on d c)\n   \
  \ (clear d))\n  (:goal (and\n      (on d s1)\n      (on e d)\n      (on g e)\n      (on b s2)\n    \
  \  (on c b)\n      (on f c)\n      (on a s3)\n      (clear s4))))\n"
objects: 11
