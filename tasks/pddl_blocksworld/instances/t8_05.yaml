task: pddl_blocksworld
id: t8_05
tier: 8
seed: 820256
reference: {answer: '(move h s2 e)

    (move a b s2)

    (move b c a)

    (move d s1 b)

    (move h e d)

    (move e f s1)

    (move c g e)

    (move h d c)

    (move f s4 d)

    (move g s3 f)

    (move h c g)

    (move c e s3)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.864}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on d s1)\n    (clear d)\n    (on h s2)\n    (clear\
  \ h)\n    (on g s3)\n    (on c g)\n    (on b c)\n    (on a b)\n    (clear a)\n    (on f s4)\n    (on\
  \ e f)\n    (clear e))\n  (:goal (and\n      (on e s1)\n      (on a s2)\n      (on b a)\n      (on d\
  \ b)\n      (on f d)\n      (on g f)\n      (on h g)\n      (on c s3)\n      (clear s4))))\n"
objects: 12
