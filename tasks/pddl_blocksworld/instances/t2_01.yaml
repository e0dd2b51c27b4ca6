task: pddl_blocksworld
id: t2_01
tier: 2
seed: 220252
reference: {answer: '(move d s3 a)

    (move b s1 s3)

    (move e c s1)

    (move c s2 b)

    (move d a c)

    (move e s1 d)

    (move a s4 s1)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.597}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on c s2)\n    (on e c)\n\
  \    (clear e)\n    (on d s3)\n    (clear d)\n    (on a s4)\n    (clear a))\n  (:goal (and\n      (on\
  \ a s1)\n      (clear s2)\n      (on b s3)\n      (on c b)\n      (on d c)\n      (on e d)\n      (clear\
  \ s4))))\n"
objects: 9
