task: pddl_blocksworld
id: t11_01
tier: 11
seed: 1120252
reference: {answer: '(move i h s3)

    (move h g i)

    (move g s1 h)

    (move f a g)

    (move a b f)

    (move b d s1)

    (move d j b)

    (move j c d)

    (move c e a)

    (move e s2 j)

    (move c a e)

    (move a f s2)

    (move c e a)

    (move f g c)

    (move g h f)

    (move e j h)

    (move j d g)

    (move e h d)

    (move h i e)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.002}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on g s1)\n    (on h g)\n    (on i h)\n    (clear\
  \ i)\n    (on e s2)\n    (on c e)\n    (on j c)\n    (on d j)\n    (on b d)\n    (on a b)\n    (on f\
  \ a)\n    (clear f)\n    (clear s3))\n  (:goal (and\n      (on b s1)\n      (on d b)\n      (on e d)\n\
  \      (on h e)\n      (on a s2)\n      (on c a)\n      (on f c)\n      (on g f)\n      (on j g)\n \
  \     (on i s3))))\n"
objects: 13
