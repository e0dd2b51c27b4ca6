task: pddl_blocksworld
id: t5_08
tier: 5
seed: 520259
reference: {answer: '(move a d s3)

    (move d c a)

    (move f g d)

    (move g s2 f)

    (move c e g)

    (move e b c)

    (move b s1 s2)

    (move e c b)

    (move c g s1)

    (move e b c)

    (move g f e)

    (move f d b)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.626}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on e b)\n    (on c e)\n    (on d c)\n\
  \    (on a d)\n    (clear a)\n    (on g s2)\n    (on f g)\n    (clear f)\n    (clear s3))\n  (:goal\
  \ (and\n      (on c s1)\n      (on e c)\n      (on g e)\n      (on b s2)\n      (on f b)\n      (on\
  \ a s3)\n      (on d a))))\n"
objects: 10
