task: pddl_blocksworld
id: t7_01
tier: 7
seed: 720252
reference: {answer: '(move c a f)

    (move a s2 c)

    (move g s1 s2)

    (move a c s1)

    (move c f a)

    (move f d g)

    (move d b c)

    (move f g d)

    (move g s2 f)

    (move b e s2)

    (move g f b)

    (move e h f)

    (move h s3 g)

    (move e f s3)

    (move f d e)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.186}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on g s1)\n    (clear g)\n    (on a s2)\n    (on\
  \ c a)\n    (clear c)\n    (on h s3)\n    (on e h)\n    (on b e)\n    (on d b)\n    (on f d)\n    (clear\
  \ f))\n  (:goal (and\n      (on a s1)\n      (on c a)\n      (on d c)\n      (on b s2)\n      (on g\
  \ b)\n      (on h g)\n      (on e s3)\n      (on f e))))\n"
objects: 11
