task: pddl_blocksworld
id: t4_04
tier: 4
seed: 420255
reference: {answer: '(move d c s2)

    (move a f b)

    (move c s1 d)

    (move f s3 s1)

    (move a b s3)

    (move b e a)

    (move c d b)

    (move e s4 d)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.491}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on d c)\n    (clear d)\n    (clear\
  \ s2)\n    (on f s3)\n    (on a f)\n    (clear a)\n    (on e s4)\n    (on b e)\n    (clear b))\n  (:goal\
  \ (and\n      (on f s1)\n      (on d s2)\n      (on e d)\n      (on a s3)\n      (on b a)\n      (on\
  \ c b)\n      (clear s4))))\n"
objects: 10
