task: pddl_blocksworld
id: t4_05
tier: 4
seed: 420256
reference: {answer: '(move b c s2)

    (move d s1 b)

    (move a f s1)

    (move c e a)

    (move f s4 c)

    (move e s3 f)

    (move d b s3)

    (move e f d)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.701}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on d s1)\n    (clear d)\n    (clear s2)\n    (on\
  \ e s3)\n    (on c e)\n    (on b c)\n    (clear b)\n    (on f s4)\n    (on a f)\n    (clear a))\n  (:goal\
  \ (and\n      (on a s1)\n      (on c a)\n      (on f c)\n      (on b s2)\n      (on d s3)\n      (on\
  \ e d)\n      (clear s4))))\n"
objects: 10
