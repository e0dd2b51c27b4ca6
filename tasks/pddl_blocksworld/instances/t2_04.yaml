task: pddl_blocksworld
id: t2_04
tier: 2
seed: 220255
reference: {answer: '(move a b s1)

    (move b e a)

    (move d c b)

    (move c s2 s3)

    (move e s4 c)', cost: 5.0, lower_bound: 5.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.741}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on c s2)\n    (on d c)\n    (clear\
  \ d)\n    (clear s3)\n    (on e s4)\n    (on b e)\n    (on a b)\n    (clear a))\n  (:goal (and\n   \
  \   (on a s1)\n      (on b a)\n      (on d b)\n      (clear s2)\n      (on c s3)\n      (on e c)\n \
  \     (clear s4))))\n"
objects: 9
