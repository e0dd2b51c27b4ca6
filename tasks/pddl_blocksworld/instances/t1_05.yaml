task: pddl_blocksworld
id: t1_05
tier: 1
seed: 120256
reference: {answer: '(move a c d)

    (move c s3 a)

    (move b e s3)

    (move c a b)

    (move e s1 c)

    (move a d s1)

    (move e c a)

    (move d s2 c)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.285}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on b e)\n    (clear b)\n    (on d s2)\n\
  \    (clear d)\n    (on c s3)\n    (on a c)\n    (clear a))\n  (:goal (and\n      (on a s1)\n      (on\
  \ e a)\n      (clear s2)\n      (on b s3)\n      (on c b)\n      (on d c))))\n"
objects: 8
