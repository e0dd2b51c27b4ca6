task: pddl_blocksworld
id: t3_02
tier: 3
seed: 320253
reference: {answer: '(move e d a)

    (move d s1 e)

    (move b f s1)

    (move d e b)

    (move f s2 d)

    (move e a f)

    (move a c s2)

    (move e f c)

    (move f d e)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.437}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on e d)\n    (clear e)\n    (on f s2)\n\
  \    (on b f)\n    (clear b)\n    (on c s3)\n    (on a c)\n    (clear a))\n  (:goal (and\n      (on\
  \ b s1)\n      (on d b)\n      (on a s2)\n      (on c s3)\n      (on e c)\n      (on f e))))\n"
objects: 9
