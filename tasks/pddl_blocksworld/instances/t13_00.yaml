task: pddl_blocksworld
id: t13_00
tier: 13
seed: 1320251
reference: {answer: '(move e a g)

    (move a k e)

    (move k c h)

    (move c s1 a)

    (move k h s1)

    (move h i k)

    (move i j h)

    (move j d i)

    (move d s2 j)

    (move c a s2)

    (move a e d)

    (move e g c)

    (move g f a)

    (move f b e)

    (move g a f)

    (move b s3 g)

    (move a d s3)

    (move b g a)

    (move d j b)

    (move j i g)

    (move i h d)

    (move j g i)

    (move h k g)

    (move k s1 h)', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 52.883}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (on k c)\n    (on a k)\n   \
  \ (on e a)\n    (clear e)\n    (on d s2)\n    (on j d)\n    (on i j)\n    (on h i)\n    (clear h)\n\
  \    (on b s3)\n    (on f b)\n    (on g f)\n    (clear g))\n  (:goal (and\n      (clear s1)\n      (on\
  \ c s2)\n      (on e c)\n      (on f e)\n      (on g f)\n      (on h g)\n      (on k h)\n      (on a\
  \ s3)\n      (on b a)\n      (on d b)\n      (on i d)\n      (on j i))))\n"
objects: 14
