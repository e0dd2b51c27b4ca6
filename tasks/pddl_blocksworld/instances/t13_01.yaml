task: pddl_blocksworld
id: t13_01
tier: 13
seed: 1320252
reference: {answer: '(move c k j)

    (move k b h)

    (move c j b)

    (move j f k)

    (move f d j)

    (move d a c)

    (move a s2 d)

    (move f j s2)

    (move j k f)

    (move k h j)

    (move h g k)

    (move g i h)

    (move i e g)

    (move a d i)

    (move e s1 d)

    (move a i s1)

    (move i g a)

    (move g h e)

    (move i a g)

    (move h k a)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 11.528}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on i e)\n    (on g i)\n   \
  \ (on h g)\n    (clear h)\n    (on a s2)\n    (on d a)\n    (on f d)\n    (on j f)\n    (clear j)\n\
  \    (on b s3)\n    (on k b)\n    (on c k)\n    (clear c))\n  (:goal (and\n      (on a s1)\n      (on\
  \ h a)\n      (on f s2)\n      (on j f)\n      (on k j)\n      (on b s3)\n      (on c b)\n      (on\
  \ d c)\n      (on e d)\n      (on g e)\n      (on i g))))\n"
objects: 14
