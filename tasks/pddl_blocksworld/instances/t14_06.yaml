task: pddl_blocksworld
id: t14_06
tier: 14
seed: 1420257
reference: {answer: '(move d a e)

    (move a f c)

    (move f s2 a)

    (move d e s2)

    (move e k d)

    (move k b e)

    (move i j k)

    (move j s1 i)

    (move b h s1)

    (move f a h)

    (move a c j)

    (move c g b)

    (move f h c)

    (move h s3 f)

    (move a j s3)

    (move g s4 a)

    (move j i g)

    (move i k h)

    (move k e i)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 14.152}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on j s1)\n    (on i j)\n    (clear i)\n\
  \    (on f s2)\n    (on a f)\n    (on d a)\n    (clear d)\n    (on h s3)\n    (on b h)\n    (on k b)\n\
  \    (on e k)\n    (clear e)\n    (on g s4)\n    (on c g)\n    (clear c))\n  (:goal (and\n      (on\
  \ b s1)\n      (on c b)\n      (on f c)\n      (on h f)\n      (on i h)\n      (on k i)\n      (on d\
  \ s2)\n      (on e d)\n      (on a s3)\n      (on g a)\n      (on j g)\n      (clear s4))))\n"
objects: 15
