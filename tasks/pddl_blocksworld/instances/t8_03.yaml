task: pddl_blocksworld
id: t8_03
tier: 8
seed: 820254
reference: {answer: '(move b c g)

    (move c f s2)

    (move f d b)

    (move d s3 c)

    (move e a d)

    (move a h s3)

    (move h s1 e)

    (move f b s1)

    (move b g a)

    (move g s4 b)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.754}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on h s1)\n    (on a h)\n    (on e a)\n    (clear\
  \ e)\n    (clear s2)\n    (on d s3)\n    (on f d)\n    (on c f)\n    (on b c)\n    (clear b)\n    (on\
  \ g s4)\n    (clear g))\n  (:goal (and\n      (on f s1)\n      (on c s2)\n      (on d c)\n      (on\
  \ e d)\n      (on h e)\n      (on a s3)\n      (on b a)\n      (on g b)\n      (clear s4))))\n"
objects: 12
