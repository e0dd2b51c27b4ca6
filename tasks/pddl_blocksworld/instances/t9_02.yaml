task: pddl_blocksworld
id: t9_02
tier: 9
seed: 920253
reference: {answer: '(move b i g)

    (move i h s3)

    (move h c i)

    (move c e h)

    (move e s2 c)

    (move b g s2)

    (move g a e)

    (move b s2 g)

    (move a d s2)

    (move b g a)

    (move d f b)

    (move g e d)

    (move f s1 g)

    (move e c f)

    (move c h s1)

    (move h i c)

    (move i s3 h)

    (move e f s3)

    (move f g e)

    (move i h f)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 9.295}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on d f)\n    (on a d)\n    (on\
  \ g a)\n    (clear g)\n    (on e s2)\n    (on c e)\n    (on h c)\n    (on i h)\n    (on b i)\n    (clear\
  \ b)\n    (clear s3))\n  (:goal (and\n      (on c s1)\n      (on h c)\n      (on a s2)\n      (on b\
  \ a)\n      (on d b)\n      (on g d)\n      (on e s3)\n      (on f e)\n      (on i f))))\n"
objects: 12
