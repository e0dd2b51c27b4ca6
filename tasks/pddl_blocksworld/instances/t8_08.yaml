task: pddl_blocksworld
id: t8_08
tier: 8
seed: 820259
reference: {answer: '(move f c d)

    (move c a b)

    (move e s1 c)

    (move a s2 s1)

    (move f d a)

    (move d h s2)

    (move e c d)

    (move h g f)

    (move g s3 e)

    (move c b g)

    (move b s4 s3)

    (move c g b)

    (move h f c)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.499}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (clear e)\n    (on a s2)\n    (on\
  \ c a)\n    (on f c)\n    (clear f)\n    (on g s3)\n    (on h g)\n    (on d h)\n    (clear d)\n    (on\
  \ b s4)\n    (clear b))\n  (:goal (and\n      (on a s1)\n      (on f a)\n      (on d s2)\n      (on\
  \ e d)\n      (on g e)\n      (on b s3)\n      (on c b)\n      (on h c)\n      (clear s4))))\n"
objects: 12
