task: pddl_blocksworld
id: t14_05
tier: 14
seed: 1420256
reference: {answer: '(move h g j)

    (move g s2 h)

    (move f c g)

    (move c e s2)

    (move d a c)

    (move e s3 d)

    (move f g e)

    (move g h s3)

    (move h j f)

    (move j k h)

    (move k i j)

    (move i s1 k)

    (move a b s1)

    (move g s3 a)

    (move b s4 s3)

    (move i k b)

    (move k j i)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 5.348}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on i s1)\n    (on k i)\n    (on j k)\n\
  \    (clear j)\n    (on g s2)\n    (on h g)\n    (clear h)\n    (on e s3)\n    (on c e)\n    (on f c)\n\
  \    (clear f)\n    (on b s4)\n    (on a b)\n    (on d a)\n    (clear d))\n  (:goal (and\n      (on\
  \ a s1)\n      (on g a)\n      (on c s2)\n      (on d c)\n      (on e d)\n      (on f e)\n      (on\
  \ h f)\n      (on j h)\n      (on b s3)\n      (on i b)\n      (on k i)\n      (clear s4))))\n"
objects: 15
