task: pddl_blocksworld
id: t14_04
tier: 14
seed: 1420255
reference: {answer: '(move j a i)

    (move a s1 j)

    (move d c s1)

    (move c k a)

    (move k f d)

    (move g b k)

    (move f s2 g)

    (move b s4 s2)

    (move c a b)

    (move a j f)

    (move j i s4)

    (move i e a)

    (move e h c)

    (move h s3 e)

    (move i a h)

    (move a f s3)

    (move f g a)

    (move g k f)

    (move j s4 g)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 15.333}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on j a)\n    (clear j)\n\
  \    (on f s2)\n    (on k f)\n    (on c k)\n    (on d c)\n    (clear d)\n    (on h s3)\n    (on e h)\n\
  \    (on i e)\n    (clear i)\n    (on b s4)\n    (on g b)\n    (clear g))\n  (:goal (and\n      (on\
  \ d s1)\n      (on k d)\n      (on b s2)\n      (on c b)\n      (on e c)\n      (on h e)\n      (on\
  \ i h)\n      (on a s3)\n      (on f a)\n      (on g f)\n      (on j g)\n      (clear s4))))\n"
objects: 15
