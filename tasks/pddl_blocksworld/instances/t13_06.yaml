task: pddl_blocksworld
id: t13_06
tier: 13
seed: 1320257
reference: {answer: '(move j a k)

    (move b g a)

    (move g e j)

    (move e s2 g)

    (move b a e)

    (move a d s2)

    (move b e a)

    (move d s1 b)

    (move e g d)

    (move g j e)

    (move j k g)

    (move k f j)

    (move f c k)

    (move c h s1)

    (move h i c)

    (move i s3 h)

    (move f k s3)

    (move k j i)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.166}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on a d)\n    (on j a)\n   \
  \ (clear j)\n    (on e s2)\n    (on g e)\n    (on b g)\n    (clear b)\n    (on i s3)\n    (on h i)\n\
  \    (on c h)\n    (on f c)\n    (on k f)\n    (clear k))\n  (:goal (and\n      (on c s1)\n      (on\
  \ h c)\n      (on i h)\n      (on k i)\n      (on a s2)\n      (on b a)\n      (on d b)\n      (on e\
  \ d)\n      (on g e)\n      (on j g)\n      (on f s3))))\n"
objects: 14
