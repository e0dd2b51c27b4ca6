task: pddl_blocksworld
id: t11_04
tier: 11
seed: 1120255
reference: {answer: '(move f c i)

    (move b d f)

    (move c s2 b)

    (move d j s2)

    (move j a d)

    (move c b j)

    (move b f c)

    (move a s1 b)

    (move f i s1)

    (move i h a)

    (move h g i)

    (move g e f)

    (move h i e)

    (move i a g)

    (move h e i)

    (move e s3 h)

    (move a b s3)

    (move b c a)

    (move c j b)

    (move j d c)

    (move e h d)

    (move h i e)', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 12.189}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (on j a)\n    (on d j)\n    (on\
  \ b d)\n    (clear b)\n    (on c s2)\n    (on f c)\n    (clear f)\n    (on e s3)\n    (on g e)\n   \
  \ (on h g)\n    (on i h)\n    (clear i))\n  (:goal (and\n      (on f s1)\n      (on g f)\n      (on\
  \ i g)\n      (on d s2)\n      (on e d)\n      (on h e)\n      (on a s3)\n      (on b a)\n      (on\
  \ c b)\n      (on j c))))\n"
objects: 13
