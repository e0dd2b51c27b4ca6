task: pddl_blocksworld
id: t3_09
tier: 3
seed: 320260
reference: {answer: '(move a e d)

    (move e b s3)

    (move b s2 e)

    (move a d s2)

    (move b e a)

    (move d c e)

    (move c f d)

    (move f s1 b)

    (move c d s1)

    (move d e c)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.571}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on c f)\n    (on d c)\n    (clear d)\n\
  \    (on b s2)\n    (on e b)\n    (on a e)\n    (clear a)\n    (clear s3))\n  (:goal (and\n      (on\
  \ c s1)\n      (on d c)\n      (on a s2)\n      (on b a)\n      (on f b)\n      (on e s3))))\n"
objects: 9
