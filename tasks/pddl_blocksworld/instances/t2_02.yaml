task: pddl_blocksworld
id: t2_02
tier: 2
seed: 220253
reference: {answer: '(move c s2 s1)

    (move a d s2)

    (move b e a)

    (move c s1 b)

    (move d s3 s1)

    (move e s4 s3)', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.776}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on c s2)\n    (clear c)\n    (on d\
  \ s3)\n    (on a d)\n    (clear a)\n    (on e s4)\n    (on b e)\n    (clear b))\n  (:goal (and\n   \
  \   (on d s1)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on e s3)\n      (clear s4))))\n"
objects: 9
