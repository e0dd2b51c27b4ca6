task: pddl_blocksworld
id: t7_02
tier: 7
seed: 720253
reference: {answer: '(move h a c)

    (move b d h)

    (move a f b)

    (move f s3 a)

    (move d e s3)

    (move e g d)

    (move g s1 e)

    (move f a g)

    (move a b s1)

    (move b h a)

    (move h c f)

    (move c s2 b)

    (move h f c)

    (move f g s2)

    (move g e f)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.538}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on g s1)\n    (on e g)\n    (on d e)\n    (on b\
  \ d)\n    (clear b)\n    (on c s2)\n    (clear c)\n    (on f s3)\n    (on a f)\n    (on h a)\n    (clear\
  \ h))\n  (:goal (and\n      (on a s1)\n      (on b a)\n      (on c b)\n      (on h c)\n      (on f s2)\n\
  \      (on g f)\n      (on d s3)\n      (on e d))))\n"
objects: 11
