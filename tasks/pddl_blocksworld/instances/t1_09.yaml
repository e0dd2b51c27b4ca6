task: pddl_blocksworld
id: t1_09
tier: 1
seed: 120260
reference: {answer: '(move b e d)

    (move e s2 a)

    (move b d e)

    (move d c s2)

    (move c s3 d)

    (move b e s3)

    (move c d b)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.531}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on e s2)\n    (on b e)\n\
  \    (clear b)\n    (on c s3)\n    (on d c)\n    (clear d))\n  (:goal (and\n      (on a s1)\n      (on\
  \ e a)\n      (on d s2)\n      (on b s3)\n      (on c b))))\n"
objects: 8
