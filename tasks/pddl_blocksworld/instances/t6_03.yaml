task: pddl_blocksworld
id: t6_03
tier: 6
seed: 620254
reference: {answer: '(move d e g)

    (move e b c)

    (move f a e)

    (move d g f)

    (move b s1 d)

    (move g s2 s1)

    (move a s4 s2)

    (move b d a)

    (move d f b)

    (move f e d)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.126}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (on e b)\n    (on d e)\n    (clear\
  \ d)\n    (on g s2)\n    (clear g)\n    (on c s3)\n    (clear c)\n    (on a s4)\n    (on f a)\n    (clear\
  \ f))\n  (:goal (and\n      (on g s1)\n      (on a s2)\n      (on b a)\n      (on d b)\n      (on f\
  \ d)\n      (on c s3)\n      (on e c)\n      (clear s4))))\n"
objects: 11
