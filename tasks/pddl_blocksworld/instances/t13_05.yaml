task: pddl_blocksworld
id: t13_05
tier: 13
seed: 1320256
reference: {answer: '(move e d j)

    (move a c e)

    (move d b c)

    (move b f d)

    (move f h b)

    (move h s3 f)

    (move a e s3)

    (move e j a)

    (move h f e)

    (move j g h)

    (move g k j)

    (move f b g)

    (move k s1 f)

    (move b d s1)

    (move d c k)

    (move c i b)

    (move i s2 c)

    (move d k s2)

    (move k f i)

    (move f g d)

    (move g j f)', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 10.651}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on k s1)\n    (on g k)\n    (on j g)\n   \
  \ (clear j)\n    (on i s2)\n    (on c i)\n    (on a c)\n    (clear a)\n    (on h s3)\n    (on f h)\n\
  \    (on b f)\n    (on d b)\n    (on e d)\n    (clear e))\n  (:goal (and\n      (on b s1)\n      (on\
  \ c b)\n      (on i c)\n      (on k i)\n      (on d s2)\n      (on f d)\n      (on g f)\n      (on a\
  \ s3)\n      (on e a)\n      (on h e)\n      (on j h))))\n"
objects: 14
