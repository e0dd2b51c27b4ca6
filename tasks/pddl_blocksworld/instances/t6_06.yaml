task: pddl_blocksworld
id: t6_06
tier: 6
seed: 620257
reference: {answer: '(move f e s4)

    (move g a f)

    (move e s2 g)

    (move a d s2)

    (move b s3 a)

    (move d c b)

    (move c s1 s3)

    (move d b c)

    (move e g d)

    (move g f e)

    (move f s4 s1)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.342}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on d c)\n    (on a d)\n    (on g\
  \ a)\n    (clear g)\n    (on e s2)\n    (on f e)\n    (clear f)\n    (on b s3)\n    (clear b)\n    (clear\
  \ s4))\n  (:goal (and\n      (on f s1)\n      (on a s2)\n      (on b a)\n      (on c s3)\n      (on\
  \ d c)\n      (on e d)\n      (on g e)\n      (clear s4))))\n"
objects: 11
