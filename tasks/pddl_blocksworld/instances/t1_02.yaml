task: pddl_blocksworld
id: t1_02
tier: 1
seed: 120253
reference: {answer: '(move e d s2)

    (move a b d)

    (move b s1 e)

    (move a d s1)

    (move b e a)

    (move d c e)

    (move c s3 b)

    (move d e c)

    (move e s2 s3)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.385}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on a b)\n    (clear a)\n    (clear s2)\n\
  \    (on c s3)\n    (on d c)\n    (on e d)\n    (clear e))\n  (:goal (and\n      (on a s1)\n      (on\
  \ b a)\n      (on c b)\n      (on d c)\n      (clear s2)\n      (on e s3))))\n"
objects: 8
