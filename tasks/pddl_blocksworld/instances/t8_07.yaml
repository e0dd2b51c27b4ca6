task: pddl_blocksworld
id: t8_07
tier: 8
seed: 820258
reference: {answer: '(move a g h)

    (move d f s3)

    (move f s1 d)

    (move g b a)

    (move b c f)

    (move c e s1)

    (move g a c)

    (move e s2 g)

    (move a h s2)

    (move b f a)

    (move e g b)

    (move h s4 e)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.962}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on f s1)\n    (on d f)\n    (clear d)\n    (on\
  \ e s2)\n    (on c e)\n    (on b c)\n    (on g b)\n    (on a g)\n    (clear a)\n    (clear s3)\n   \
  \ (on h s4)\n    (clear h))\n  (:goal (and\n      (on c s1)\n      (on g c)\n      (on a s2)\n     \
  \ (on b a)\n      (on e b)\n      (on h e)\n      (on d s3)\n      (on f d)\n      (clear s4))))\n"
objects: 12
