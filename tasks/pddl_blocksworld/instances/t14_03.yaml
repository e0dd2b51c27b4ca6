task: pddl_blocksworld
id: t14_03
tier: 14
seed: 1420254
reference: {answer: '(move b h g)

    (move h i s4)

    (move i s3 h)

    (move a d s3)

    (move b g a)

    (move d e b)

    (move e s2 d)

    (move i h e)

    (move g f h)

    (move f j g)

    (move j c i)

    (move c k s2)

    (move k s1 c)

    (move f g s1)

    (move j i f)

    (move k c j)

    (move g h c)

    (move h s4 g)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.171}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on k s1)\n    (on c k)\n    (on j c)\n\
  \    (on f j)\n    (on g f)\n    (clear g)\n    (on e s2)\n    (on d e)\n    (on a d)\n    (clear a)\n\
  \    (on i s3)\n    (on h i)\n    (on b h)\n    (clear b)\n    (clear s4))\n  (:goal (and\n      (on\
  \ f s1)\n      (on j f)\n      (on k j)\n      (on c s2)\n      (on g c)\n      (on h g)\n      (on\
  \ a s3)\n      (on b a)\n      (on d b)\n      (on e d)\n      (on i e)\n      (clear s4))))\n"
objects: 15
