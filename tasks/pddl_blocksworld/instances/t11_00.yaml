task: pddl_blocksworld
id: t11_00
tier: 11
seed: 1120251
reference: {answer: '(move a f i)

    (move j e f)

    (move e b j)

    (move b s1 e)

    (move a i s1)

    (move b e a)

    (move i g b)

    (move g c i)

    (move e j c)

    (move j f g)

    (move f d j)

    (move e c f)

    (move d s3 e)

    (move c h s3)

    (move h s2 c)

    (move d e s2)

    (move e f d)

    (move f j e)

    (move j g h)

    (move g i f)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.66}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on e b)\n    (on j e)\n    (clear\
  \ j)\n    (on h s2)\n    (on c h)\n    (on g c)\n    (on i g)\n    (clear i)\n    (on d s3)\n    (on\
  \ f d)\n    (on a f)\n    (clear a))\n  (:goal (and\n      (on a s1)\n      (on b a)\n      (on i b)\n\
  \      (on d s2)\n      (on e d)\n      (on f e)\n      (on g f)\n      (on c s3)\n      (on h c)\n\
  \      (on j h))))\n"
objects: 13
