task: pddl_blocksworld
id: t5_00
tier: 5
seed: 520251
reference: {answer: '(move d a f)

    (move a g d)

    (move g b a)

    (move c s2 g)

    (move b s1 s2)

    (move c g b)

    (move g a c)

    (move a d s1)

    (move d f a)

    (move f e d)

    (move g c f)

    (move e s3 c)

    (move g f e)

    (move f d s3)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.174}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on g b)\n    (on a g)\n    (on d a)\n\
  \    (clear d)\n    (on c s2)\n    (clear c)\n    (on e s3)\n    (on f e)\n    (clear f))\n  (:goal\
  \ (and\n      (on a s1)\n      (on d a)\n      (on b s2)\n      (on c b)\n      (on e c)\n      (on\
  \ g e)\n      (on f s3))))\n"
objects: 10
