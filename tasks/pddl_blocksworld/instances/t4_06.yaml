task: pddl_blocksworld
id: t4_06
tier: 4
seed: 420257
reference: {answer: '(move b d s1)

    (move f s4 b)

    (move d c f)

    (move c s2 s4)

    (move a e s2)

    (move d f a)

    (move e s3 d)

    (move c s4 s3)

    (move e d c)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.37}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on c s2)\n    (on d c)\n    (on b\
  \ d)\n    (clear b)\n    (on e s3)\n    (on a e)\n    (clear a)\n    (on f s4)\n    (clear f))\n  (:goal\
  \ (and\n      (on b s1)\n      (on f b)\n      (on a s2)\n      (on d a)\n      (on c s3)\n      (on\
  \ e c)\n      (clear s4))))\n"
objects: 10
