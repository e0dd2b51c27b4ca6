task: pddl_blocksworld
id: t10_02
tier: 10
seed: 1020253
reference: {answer: '(move b e s2)

    (move d a b)

    (move c h d)

    (move h s3 a)

    (move e g s3)

    (move h a e)

    (move g i h)

    (move i s1 g)

    (move a f s1)

    (move c d a)

    (move f s4 d)

    (move i g f)

    (move g h c)

    (move i f g)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 4.019}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on i s1)\n    (on g i)\n    (on e g)\n    (on\
  \ b e)\n    (clear b)\n    (clear s2)\n    (on h s3)\n    (on c h)\n    (clear c)\n    (on f s4)\n \
  \   (on a f)\n    (on d a)\n    (clear d))\n  (:goal (and\n      (on a s1)\n      (on c a)\n      (on\
  \ g c)\n      (on i g)\n      (on b s2)\n      (on d b)\n      (on f d)\n      (on e s3)\n      (on\
  \ h e)\n      (clear s4))))\n"
objects: 13
