task: pddl_blocksworld
id: t5_03
tier: 5
seed: 520254
reference: {answer: '(move b e g)

    (move f s2 b)

    (move e a f)

    (move a s1 s2)

    (move e f a)

    (move f b e)

    (move b g s1)

    (move g d f)

    (move d c b)

    (move g f c)

    (move f e d)

    (move g c f)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.944}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (on e a)\n    (on b e)\n    (clear b)\n\
  \    (on f s2)\n    (clear f)\n    (on c s3)\n    (on d c)\n    (on g d)\n    (clear g))\n  (:goal (and\n\
  \      (on b s1)\n      (on d b)\n      (on f d)\n      (on g f)\n      (on a s2)\n      (on e a)\n\
  \      (on c s3))))\n"
objects: 10
