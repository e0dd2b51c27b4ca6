task: pddl_blocksworld
id: t1_06
tier: 1
seed: 120257
reference: {answer: '(move e b a)

    (move b s1 s2)

    (move e a b)

    (move a c s1)

    (move c d e)

    (move d s3 a)

    (move c e s3)

    (move e b d)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.41}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on e b)\n    (clear e)\n    (clear s2)\n\
  \    (on d s3)\n    (on c d)\n    (on a c)\n    (clear a))\n  (:goal (and\n      (on a s1)\n      (on\
  \ d a)\n      (on e d)\n      (on b s2)\n      (on c s3))))\n"
objects: 8
