task: pddl_blocksworld
id: t1_08
tier: 1
seed: 120259
reference: {answer: '(move e s1 a)

    (move c d s1)

    (move e a c)

    (move d s2 e)

    (move a b s2)

    (move d e a)', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.381}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (clear e)\n    (on d s2)\n    (on c d)\n\
  \    (clear c)\n    (on b s3)\n    (on a b)\n    (clear a))\n  (:goal (and\n      (on c s1)\n      (on\
  \ e c)\n      (on a s2)\n      (on d a)\n      (on b s3))))\n"
objects: 8
