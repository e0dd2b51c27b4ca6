task: pddl_blocksworld
id: t1_07
tier: 1
seed: 120258
reference: {answer: '(move d b e)

    (move b a c)

    (move a s3 d)

    (move b c s3)

    (move c s1 b)

    (move a d s1)

    (move d e c)

    (move e s2 d)

    (move a s1 s2)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.278}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (clear c)\n    (on e s2)\n    (clear e)\n\
  \    (on a s3)\n    (on b a)\n    (on d b)\n    (clear d))\n  (:goal (and\n      (clear s1)\n      (on\
  \ a s2)\n      (on b s3)\n      (on c b)\n      (on d c)\n      (on e d))))\n"
objects: 8
