task: pddl_blocksworld
id: t5_04
tier: 5
seed: 520255
reference: {answer: '(move e c s3)

    (move c a d)

    (move e s3 c)

    (move a f s3)

    (move e c a)

    (move f s2 e)

    (move c d s2)

    (move d g c)

    (move f e d)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.735}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on g b)\n    (on d g)\n    (clear d)\n\
  \    (on f s2)\n    (on a f)\n    (on c a)\n    (on e c)\n    (clear e)\n    (clear s3))\n  (:goal (and\n\
  \      (on b s1)\n      (on g b)\n      (on c s2)\n      (on d c)\n      (on f d)\n      (on a s3)\n\
  \      (on e a))))\n"
objects: 10
