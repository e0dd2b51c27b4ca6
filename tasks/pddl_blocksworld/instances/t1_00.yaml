task: pddl_blocksworld
id: t1_00
tier: 1
seed: 120251
reference: {answer: '(move b c s1)

    (move c a b)

    (move a e s2)

    (move e d c)

    (move a s2 e)

    (move d s3 s2)

    (move a e s3)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.31}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (clear s1)\n    (clear s2)\n    (on d s3)\n    (on e d)\n\
  \    (on a e)\n    (on c a)\n    (on b c)\n    (clear b))\n  (:goal (and\n      (on b s1)\n      (on\
  \ c b)\n      (on e c)\n      (on d s2)\n      (on a s3))))\n"
objects: 8
