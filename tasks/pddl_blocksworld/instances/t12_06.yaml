task: pddl_blocksworld
id: t12_06
tier: 12
seed: 1220257
reference: {answer: '(move d j e)

    (move j f d)

    (move i b j)

    (move f s1 i)

    (move b h s1)

    (move g a h)

    (move a c f)

    (move c s2 b)

    (move a f s2)

    (move f i c)

    (move g h f)

    (move h s3 g)

    (move i j h)

    (move j d i)

    (move d e s3)

    (move e s4 d)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 9.902}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on f s1)\n    (on j f)\n    (on d j)\n  \
  \  (clear d)\n    (on c s2)\n    (on a c)\n    (on g a)\n    (clear g)\n    (on h s3)\n    (on b h)\n\
  \    (on i b)\n    (clear i)\n    (on e s4)\n    (clear e))\n  (:goal (and\n      (on b s1)\n      (on\
  \ c b)\n      (on f c)\n      (on g f)\n      (on h g)\n      (on i h)\n      (on j i)\n      (on a\
  \ s2)\n      (on d s3)\n      (on e d)\n      (clear s4))))\n"
objects: 14
