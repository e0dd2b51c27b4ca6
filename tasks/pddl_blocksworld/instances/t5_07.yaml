task: pddl_blocksworld
id: t5_07
tier: 5
seed: 520258
reference: {answer: '(move f s3 d)

    (move g c f)

    (move c a s3)

    (move g f a)

    (move f d g)

    (move d e c)

    (move f g d)

    (move g a f)

    (move e s2 g)

    (move a b s2)

    (move b s1 a)

    (move e g s1)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.819}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on a b)\n    (on c a)\n    (on g c)\n\
  \    (clear g)\n    (on e s2)\n    (on d e)\n    (clear d)\n    (on f s3)\n    (clear f))\n  (:goal\
  \ (and\n      (on e s1)\n      (on a s2)\n      (on b a)\n      (on c s3)\n      (on d c)\n      (on\
  \ f d)\n      (on g f))))\n"
objects: 10
