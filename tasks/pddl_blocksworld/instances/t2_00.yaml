task: pddl_blocksworld
id: t2_00
tier: 2
seed: 220251
reference: {answer: '(move a s1 s3)

    (move c b s1)

    (move d s2 a)

    (move b e s2)

    (move d a b)

    (move e s4 c)', cost: 6.0, lower_bound: 6.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.537}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on d s2)\n    (clear\
  \ d)\n    (clear s3)\n    (on e s4)\n    (on b e)\n    (on c b)\n    (clear c))\n  (:goal (and\n   \
  \   (on c s1)\n      (on e c)\n      (on b s2)\n      (on d b)\n      (on a s3)\n      (clear s4))))\n"
objects: 9
