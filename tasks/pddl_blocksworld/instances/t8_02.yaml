task: pddl_blocksworld
id: t8_02
tier: 8
seed: 820253
reference: {answer: '(move f a g)

    (move a s1 b)

    (move e s3 s1)

    (move a b s3)

    (move b c a)

    (move c s2 b)

    (move f g s2)

    (move g d f)

    (move d h c)

    (move e s1 d)

    (move g f e)

    (move h s4 g)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.15}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on f a)\n    (clear f)\n    (on\
  \ c s2)\n    (on b c)\n    (clear b)\n    (on e s3)\n    (clear e)\n    (on h s4)\n    (on d h)\n  \
  \  (on g d)\n    (clear g))\n  (:goal (and\n      (clear s1)\n      (on f s2)\n      (on a s3)\n   \
  \   (on b a)\n      (on c b)\n      (on d c)\n      (on e d)\n      (on g e)\n      (on h g)\n     \
  \ (clear s4))))\n"
objects: 12
