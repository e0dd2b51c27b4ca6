task: pddl_blocksworld
id: t4_03
tier: 4
seed: 420254
reference: {answer: '(move a s2 b)

    (move f e s2)

    (move d c f)

    (move c s3 d)

    (move a b s3)

    (move e s1 a)

    (move b s4 s1)

    (move c d b)

    (move d f c)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.541}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (on f e)\n    (clear f)\n    (on a\
  \ s2)\n    (clear a)\n    (on c s3)\n    (on d c)\n    (clear d)\n    (on b s4)\n    (clear b))\n  (:goal\
  \ (and\n      (on b s1)\n      (on c b)\n      (on d c)\n      (on f s2)\n      (on a s3)\n      (on\
  \ e a)\n      (clear s4))))\n"
objects: 10
