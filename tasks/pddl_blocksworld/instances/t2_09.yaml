task: pddl_blocksworld
id: t2_09
tier: 2
seed: 220260
reference: {answer: '(move b s3 e)

    (move a s4 s3)

    (move d s2 a)

    (move b e s2)

    (move e c b)', cost: 5.0, lower_bound: 5.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.643}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on e c)\n    (clear e)\n    (on d s2)\n\
  \    (clear d)\n    (on b s3)\n    (clear b)\n    (on a s4)\n    (clear a))\n  (:goal (and\n      (on\
  \ c s1)\n      (on b s2)\n      (on e b)\n      (on a s3)\n      (on d a)\n      (clear s4))))\n"
objects: 9
