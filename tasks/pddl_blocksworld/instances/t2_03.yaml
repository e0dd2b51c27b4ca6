task: pddl_blocksworld
id: t2_03
tier: 2
seed: 220254
reference: {answer: '(move c s4 s1)

    (move d e c)

    (move e a d)

    (move b s2 e)

    (move a s3 s2)

    (move b e a)

    (move e d s3)

    (move d c b)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.747}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on b s2)\n    (clear b)\n    (on a\
  \ s3)\n    (on e a)\n    (on d e)\n    (clear d)\n    (on c s4)\n    (clear c))\n  (:goal (and\n   \
  \   (on c s1)\n      (on a s2)\n      (on b a)\n      (on d b)\n      (on e s3)\n      (clear s4))))\n"
objects: 9
