task: pddl_blocksworld
id: t4_01
tier: 4
seed: 420252
reference: {answer: '(move a s1 s3)

    (move f c s1)

    (move e d f)

    (move d b c)

    (move b s2 a)

    (move d c b)

    (move c s4 s2)

    (move e f c)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.493}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on b s2)\n    (on d\
  \ b)\n    (on e d)\n    (clear e)\n    (clear s3)\n    (on c s4)\n    (on f c)\n    (clear f))\n  (:goal\
  \ (and\n      (on f s1)\n      (on c s2)\n      (on e c)\n      (on a s3)\n      (on b a)\n      (on\
  \ d b)\n      (clear s4))))\n"
objects: 10
