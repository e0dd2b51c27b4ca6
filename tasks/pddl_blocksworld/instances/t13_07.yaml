task: pddl_blocksworld
id: t13_07
tier: 13
seed: 1320258
reference: {answer: '(move e c j)

    (move c b e)

    (move b s1 i)

    (move c e s1)

    (move e j c)

    (move j k e)

    (move k a j)

    (move b i a)

    (move i f k)

    (move f d b)

    (move d g i)

    (move g h d)

    (move h s2 f)

    (move g d h)

    (move d i s2)

    (move g h d)

    (move i k g)

    (move k j i)

    (move j e h)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 5.073}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on c b)\n    (on e c)\n   \
  \ (clear e)\n    (on h s2)\n    (on g h)\n    (on d g)\n    (on f d)\n    (on i f)\n    (clear i)\n\
  \    (on a s3)\n    (on k a)\n    (on j k)\n    (clear j))\n  (:goal (and\n      (on c s1)\n      (on\
  \ e c)\n      (on d s2)\n      (on g d)\n      (on i g)\n      (on k i)\n      (on a s3)\n      (on\
  \ b a)\n      (on f b)\n      (on h f)\n      (on j h))))\n"
objects: 14
