task: pddl_blocksworld
id: t7_00
tier: 7
seed: 720251
reference: {answer: '(move f a s1)

    (move e h f)

    (move a b e)

    (move b g a)

    (move g c h)

    (move c d b)

    (move d s2 g)

    (move c b d)

    (move b a c)

    (move a e s2)

    (move b c a)

    (move c d b)

    (move e f c)

    (move f s1 e)

    (move d g s1)

    (move g h f)

    (move h s3 g)

    (move d s1 s3)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with astar(ipdb()) (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 7.979}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (clear s1)\n    (on d s2)\n    (on c d)\n    (on\
  \ g c)\n    (on b g)\n    (on a b)\n    (on f a)\n    (clear f)\n    (on h s3)\n    (on e h)\n    (clear\
  \ e))\n  (:goal (and\n      (clear s1)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on e\
  \ c)\n      (on f e)\n      (on g f)\n      (on h g)\n      (on d s3))))\n"
objects: 11
