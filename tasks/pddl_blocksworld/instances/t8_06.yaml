task: pddl_blocksworld
id: t8_06
tier: 8
seed: 820257
reference: {answer: '(move g f c)

    (move f s1 s4)

    (move d b s1)

    (move g c d)

    (move b h f)

    (move h a g)

    (move a s3 h)

    (move c e s3)

    (move e s2 c)

    (move a h s2)

    (move b f a)

    (move e c b)

    (move f s4 e)

    (move h g f)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 4.255}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on f s1)\n    (on g f)\n    (clear g)\n    (on\
  \ e s2)\n    (on c e)\n    (clear c)\n    (on a s3)\n    (on h a)\n    (on b h)\n    (on d b)\n    (clear\
  \ d)\n    (clear s4))\n  (:goal (and\n      (on d s1)\n      (on g d)\n      (on a s2)\n      (on b\
  \ a)\n      (on e b)\n      (on f e)\n      (on h f)\n      (on c s3)\n      (clear s4))))\n"
objects: 12
