task: pddl_blocksworld
id: t10_01
tier: 10
seed: 1020252
reference: {answer: '(move b e s2)

    (move h c a)

    (move c s1 b)

    (move h a c)

    (move a f s1)

    (move e g a)

    (move f d e)

    (move g s3 f)

    (move d i s3)

    (move g f d)

    (move h c g)

    (move i s4 h)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.463}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on h c)\n    (clear h)\n   \
  \ (clear s2)\n    (on g s3)\n    (on e g)\n    (on b e)\n    (clear b)\n    (on i s4)\n    (on d i)\n\
  \    (on f d)\n    (on a f)\n    (clear a))\n  (:goal (and\n      (on a s1)\n      (on e a)\n      (on\
  \ f e)\n      (on b s2)\n      (on c b)\n      (on d s3)\n      (on g d)\n      (on h g)\n      (on\
  \ i h)\n      (clear s4))))\n"
objects: 13
