task: pddl_blocksworld
id: t8_01
tier: 8
seed: 820252
reference: {answer: '(move d s3 c)

    (move b e s3)

    (move e s1 b)

    (move d c s1)

    (move f g d)

    (move g a e)

    (move c h a)

    (move f d c)

    (move h s4 f)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.106}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (on b e)\n    (clear b)\n    (on\
  \ a s2)\n    (on g a)\n    (on f g)\n    (clear f)\n    (on d s3)\n    (clear d)\n    (on h s4)\n  \
  \  (on c h)\n    (clear c))\n  (:goal (and\n      (on d s1)\n      (on a s2)\n      (on c a)\n     \
  \ (on f c)\n      (on h f)\n      (on b s3)\n      (on e b)\n      (on g e)\n      (clear s4))))\n"
objects: 12
