task: pddl_blocksworld
id: t14_08
tier: 14
seed: 1420259
reference: {answer: '(move b g i)

    (move j a g)

    (move a s2 e)

    (move b i s2)

    (move i f j)

    (move f c a)

    (move c d i)

    (move d s3 b)

    (move f a d)

    (move a e s3)

    (move c i a)

    (move e h c)

    (move h s1 f)

    (move i j s1)

    (move j g h)

    (move g k e)

    (move j h g)

    (move k s4 h)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.046}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on h s1)\n    (on e h)\n    (clear e)\n\
  \    (on a s2)\n    (on j a)\n    (clear j)\n    (on d s3)\n    (on c d)\n    (on f c)\n    (on i f)\n\
  \    (clear i)\n    (on k s4)\n    (on g k)\n    (on b g)\n    (clear b))\n  (:goal (and\n      (on\
  \ i s1)\n      (on b s2)\n      (on d b)\n      (on f d)\n      (on h f)\n      (on k h)\n      (on\
  \ a s3)\n      (on c a)\n      (on e c)\n      (on g e)\n      (on j g)\n      (clear s4))))\n"
objects: 15
