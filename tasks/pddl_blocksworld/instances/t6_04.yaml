task: pddl_blocksworld
id: t6_04
tier: 6
seed: 620255
reference: {answer: '(move g s2 c)

    (move b s3 s2)

    (move f e b)

    (move e a f)

    (move a s1 s3)

    (move e f a)

    (move f b e)

    (move g c f)

    (move c d b)

    (move d s4 s1)', cost: 10.0, lower_bound: 10.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.061}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on e a)\n    (on f e)\n    (clear\
  \ f)\n    (on g s2)\n    (clear g)\n    (on b s3)\n    (clear b)\n    (on d s4)\n    (on c d)\n    (clear\
  \ c))\n  (:goal (and\n      (on d s1)\n      (on b s2)\n      (on c b)\n      (on a s3)\n      (on e\
  \ a)\n      (on f e)\n      (on g f)\n      (clear s4))))\n"
objects: 11
