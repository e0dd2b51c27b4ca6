task: pddl_blocksworld
id: t2_07
tier: 2
seed: 220258
reference: {answer: '(move b s3 c)

    (move a e s3)

    (move b c a)

    (move e s1 b)

    (move c s2 s1)

    (move d s4 c)

    (move e b d)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.833}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (on a e)\n    (clear a)\n    (on c s2)\n\
  \    (clear c)\n    (on b s3)\n    (clear b)\n    (on d s4)\n    (clear d))\n  (:goal (and\n      (on\
  \ c s1)\n      (on d c)\n      (on e d)\n      (clear s2)\n      (on a s3)\n      (on b a)\n      (clear\
  \ s4))))\n"
objects: 9
