task: pddl_blocksworld
id: t7_09
tier: 7
seed: 720260
reference: {answer: '(move c g s2)

    (move e h c)

    (move g b e)

    (move h f g)

    (move b s3 h)

    (move f a s3)

    (move a d b)

    (move d s1 f)

    (move a b s1)

    (move b h a)

    (move d f b)

    (move h g d)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.741}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on a d)\n    (on f a)\n    (on h\
  \ f)\n    (on e h)\n    (clear e)\n    (clear s2)\n    (on b s3)\n    (on g b)\n    (on c g)\n    (clear\
  \ c))\n  (:goal (and\n      (on a s1)\n      (on b a)\n      (on d b)\n      (on h d)\n      (on c s2)\n\
  \      (on e c)\n      (on g e)\n      (on f s3))))\n"
objects: 11
