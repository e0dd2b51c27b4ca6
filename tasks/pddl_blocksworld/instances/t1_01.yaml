task: pddl_blocksworld
id: t1_01
tier: 1
seed: 120252
reference: {answer: '(move d a b)

    (move a s2 d)

    (move e s3 s2)

    (move a d s3)

    (move d b e)

    (move b c a)

    (move d e b)

    (move e s2 d)

    (move c s1 s2)

    (move e d c)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.325}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (on b c)\n    (clear b)\n    (on a s2)\n\
  \    (on d a)\n    (clear d)\n    (on e s3)\n    (clear e))\n  (:goal (and\n      (clear s1)\n     \
  \ (on c s2)\n      (on e c)\n      (on a s3)\n      (on b a)\n      (on d b))))\n"
objects: 8
