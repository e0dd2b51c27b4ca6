task: pddl_blocksworld
id: t6_00
tier: 6
seed: 620251
reference: {answer: '(move g s2 s1)

    (move d b g)

    (move b s3 s2)

    (move c a b)

    (move a e s3)

    (move c b a)

    (move e f b)

    (move d g c)

    (move f s4 d)

    (move g s1 f)

    (move e b s1)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.603}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on g s2)\n    (clear g)\n    (on\
  \ b s3)\n    (on d b)\n    (clear d)\n    (on f s4)\n    (on e f)\n    (on a e)\n    (on c a)\n    (clear\
  \ c))\n  (:goal (and\n      (on e s1)\n      (on b s2)\n      (on a s3)\n      (on c a)\n      (on d\
  \ c)\n      (on f d)\n      (on g f)\n      (clear s4))))\n"
objects: 11
