task: pddl_blocksworld
id: t10_08
tier: 10
seed: 1020259
reference: {answer: '(move e a i)

    (move d s1 e)

    (move a s2 s1)

    (move g b d)

    (move b c a)

    (move g d b)

    (move c h s2)

    (move h f g)

    (move f s3 c)

    (move d e s3)

    (move e i d)

    (move f c e)

    (move i s4 c)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.314}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on d s1)\n    (clear d)\n    (on a s2)\n  \
  \  (on e a)\n    (clear e)\n    (on f s3)\n    (on h f)\n    (on c h)\n    (on b c)\n    (on g b)\n\
  \    (clear g)\n    (on i s4)\n    (clear i))\n  (:goal (and\n      (on a s1)\n      (on b a)\n    \
  \  (on g b)\n      (on h g)\n      (on c s2)\n      (on i c)\n      (on d s3)\n      (on e d)\n    \
  \  (on f e)\n      (clear s4))))\n"
objects: 13
