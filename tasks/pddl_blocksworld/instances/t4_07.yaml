task: pddl_blocksworld
id: t4_07
tier: 4
seed: 420258
reference: {answer: '(move a s1 f)

    (move c s3 s1)

    (move d b s3)

    (move a f b)

    (move f e c)

    (move e s2 d)

    (move a b s2)

    (move b s4 a)

    (move f c b)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.354}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on e s2)\n    (on f\
  \ e)\n    (clear f)\n    (on c s3)\n    (clear c)\n    (on b s4)\n    (on d b)\n    (clear d))\n  (:goal\
  \ (and\n      (on c s1)\n      (on a s2)\n      (on b a)\n      (on f b)\n      (on d s3)\n      (on\
  \ e d)\n      (clear s4))))\n"
objects: 10
