task: pddl_blocksworld
id: t13_03
tier: 13
seed: 1320254
reference: {answer: '(move d j b)

    (move g c d)

    (move c i g)

    (move i a j)

    (move a f c)

    (move f s1 a)

    (move i j s1)

    (move j k f)

    (move k h i)

    (move j f k)

    (move h s3 j)

    (move f a h)

    (move a c s3)

    (move c g a)

    (move g d f)

    (move d b c)

    (move b e g)

    (move e s2 d)

    (move b g s2)

    (move g f e)

    (move f h b)

    (move g e f)

    (move h j g)

    (move j k h)', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 48.446}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on a f)\n    (on i a)\n   \
  \ (on c i)\n    (on g c)\n    (clear g)\n    (on e s2)\n    (on b e)\n    (clear b)\n    (on h s3)\n\
  \    (on k h)\n    (on j k)\n    (on d j)\n    (clear d))\n  (:goal (and\n      (on i s1)\n      (on\
  \ k i)\n      (on b s2)\n      (on f b)\n      (on g f)\n      (on h g)\n      (on j h)\n      (on a\
  \ s3)\n      (on c a)\n      (on d c)\n      (on e d))))\n"
objects: 14
