task: pddl_blocksworld
id: t11_02
tier: 11
seed: 1120253
reference: {answer: '(move b s1 f)

    (move a d s1)

    (move d i b)

    (move i c d)

    (move c j a)

    (move i d c)

    (move d b j)

    (move b f d)

    (move f h i)

    (move h e f)

    (move e g h)

    (move g s2 e)

    (move b d s2)

    (move d j b)

    (move j s3 d)

    (move g e s3)

    (move j d g)

    (move e h d)

    (move h f j)

    (move f i e)

    (move h j f)', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 8.152}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on g s2)\n   \
  \ (on e g)\n    (on h e)\n    (on f h)\n    (clear f)\n    (on j s3)\n    (on c j)\n    (on i c)\n \
  \   (on d i)\n    (on a d)\n    (clear a))\n  (:goal (and\n      (on a s1)\n      (on c a)\n      (on\
  \ i c)\n      (on b s2)\n      (on d b)\n      (on e d)\n      (on f e)\n      (on h f)\n      (on g\
  \ s3)\n      (on j g))))\n"
objects: 13
