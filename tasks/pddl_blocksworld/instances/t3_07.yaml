task: pddl_blocksworld
id: t3_07
tier: 3
seed: 320258
reference: {answer: '(move d a s2)

    (move e b d)

    (move b f a)

    (move f c e)

    (move c s3 b)

    (move f e s3)

    (move e d c)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.623}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (on d a)\n    (clear d)\n    (clear s2)\n\
  \    (on c s3)\n    (on f c)\n    (on b f)\n    (on e b)\n    (clear e))\n  (:goal (and\n      (on a\
  \ s1)\n      (on b a)\n      (on c b)\n      (on e c)\n      (on d s2)\n      (on f s3))))\n"
objects: 9
