task: pddl_blocksworld
id: t9_03
tier: 9
seed: 920254
reference: {answer: '(move i f h)

    (move g d i)

    (move f b g)

    (move b c f)

    (move d s1 b)

    (move c a s1)

    (move a e d)

    (move e s3 c)

    (move a d s3)

    (move d b a)

    (move b f d)

    (move f g e)

    (move g i f)

    (move b d g)

    (move i h d)

    (move h s2 i)

    (move b g s2)

    (move g f b)

    (move h i g)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 7.52}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on g d)\n    (clear g)\n    (on\
  \ h s2)\n    (clear h)\n    (on e s3)\n    (on a e)\n    (on c a)\n    (on b c)\n    (on f b)\n    (on\
  \ i f)\n    (clear i))\n  (:goal (and\n      (on c s1)\n      (on e c)\n      (on f e)\n      (on b\
  \ s2)\n      (on g b)\n      (on h g)\n      (on a s3)\n      (on d a)\n      (on i d))))\n"
objects: 12
