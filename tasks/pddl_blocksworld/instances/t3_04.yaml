task: pddl_blocksworld
id: t3_04
tier: 3
seed: 320255
reference: {answer: '(move f c a)

    (move e d c)

    (move f a e)

    (move d s1 f)

    (move a b s1)

    (move b s2 a)

    (move d f b)

    (move f e d)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.533}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on e d)\n    (clear e)\n    (on b s2)\n\
  \    (on a b)\n    (clear a)\n    (on c s3)\n    (on f c)\n    (clear f))\n  (:goal (and\n      (on\
  \ a s1)\n      (on b a)\n      (on d b)\n      (on f d)\n      (clear s2)\n      (on c s3)\n      (on\
  \ e c))))\n"
objects: 9
