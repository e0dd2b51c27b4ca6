task: pddl_blocksworld
id: t6_05
tier: 6
seed: 620256
reference: {answer: '(move d f b)

    (move e g d)

    (move f a e)

    (move g s3 f)

    (move a s1 s3)

    (move c s4 a)

    (move g f c)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.945}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on f a)\n    (on d f)\n    (clear\
  \ d)\n    (on b s2)\n    (clear b)\n    (on g s3)\n    (on e g)\n    (clear e)\n    (on c s4)\n    (clear\
  \ c))\n  (:goal (and\n      (clear s1)\n      (on b s2)\n      (on d b)\n      (on e d)\n      (on f\
  \ e)\n      (on a s3)\n      (on c a)\n      (on g c)\n      (clear s4))))\n"
objects: 11
