task: pddl_blocksworld
id: t5_01
tier: 5
seed: 520252
reference: {answer: '(move f a d)

    (move g s2 f)

    (move a c s2)

    (move g f c)

    (move f d g)

    (move d b f)

    (move b e a)

    (move d f b)

    (move e s3 d)

    (move f g e)

    (move g c f)

    (move c s1 s3)

    (move g f c)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.764}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (on a c)\n    (on f a)\n    (clear f)\n\
  \    (on g s2)\n    (clear g)\n    (on e s3)\n    (on b e)\n    (on d b)\n    (clear d))\n  (:goal (and\n\
  \      (clear s1)\n      (on a s2)\n      (on b a)\n      (on d b)\n      (on e d)\n      (on f e)\n\
  \      (on c s3)\n      (on g c))))\n"
objects: 10
