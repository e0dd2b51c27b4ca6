task: pddl_blocksworld
id: t14_01
tier: 14
seed: 1420252
reference: {answer: '(move c j g)

    (move b f c)

    (move j a b)

    (move a s1 j)

    (move f s3 s1)

    (move k i s3)

    (move i h f)

    (move h e k)

    (move e s2 h)

    (move a j s2)

    (move j b i)

    (move b c a)

    (move c g b)

    (move e h c)

    (move g d e)

    (move h k j)

    (move k s3 g)

    (move d s4 s3)

    (move h j d)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 22.403}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on j a)\n    (on c j)\n\
  \    (clear c)\n    (on e s2)\n    (on h e)\n    (on i h)\n    (on k i)\n    (clear k)\n    (on f s3)\n\
  \    (on b f)\n    (clear b)\n    (on d s4)\n    (on g d)\n    (clear g))\n  (:goal (and\n      (on\
  \ f s1)\n      (on i f)\n      (on j i)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on\
  \ e c)\n      (on g e)\n      (on k g)\n      (on d s3)\n      (on h d)\n      (clear s4))))\n"
objects: 15
