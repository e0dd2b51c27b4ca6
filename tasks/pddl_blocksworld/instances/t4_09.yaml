task: pddl_blocksworld
id: t4_09
tier: 4
seed: 420260
reference: {answer: '(move c s2 s4)

    (move d f s2)

    (move f a d)

    (move a s3 c)

    (move e b s3)

    (move b s1 e)

    (move a c s1)

    (move b e a)

    (move c s4 b)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.528}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (on e b)\n    (clear e)\n    (on c\
  \ s2)\n    (clear c)\n    (on a s3)\n    (on f a)\n    (on d f)\n    (clear d)\n    (clear s4))\n  (:goal\
  \ (and\n      (on a s1)\n      (on b a)\n      (on c b)\n      (on d s2)\n      (on f d)\n      (on\
  \ e s3)\n      (clear s4))))\n"
objects: 10
