task: pddl_blocksworld
id: t1_04
tier: 1
seed: 120255
reference: {answer: '(move c s3 b)

    (move a s1 s3)

    (move c b s1)

    (move b d a)

    (move c s1 b)

    (move d e s1)

    (move e s2 d)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.259}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on e s2)\n    (on d e)\n\
  \    (on b d)\n    (clear b)\n    (on c s3)\n    (clear c))\n  (:goal (and\n      (on d s1)\n      (on\
  \ e d)\n      (clear s2)\n      (on a s3)\n      (on b a)\n      (on c b))))\n"
objects: 8
