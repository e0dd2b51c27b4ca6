task: pddl_blocksworld
id: t9_01
tier: 9
seed: 920252
reference: {answer: '(move d a i)

    (move h f d)

    (move a c h)

    (move f g c)

    (move g s3 f)

    (move a h s3)

    (move h d g)

    (move d i h)

    (move i b d)

    (move b e a)

    (move i d e)

    (move d h b)

    (move h g d)

    (move i e h)

    (move g f i)

    (move f c g)

    (move c s2 f)

    (move e s1 s2)

    (move c f s1)

    (move f g e)

    (move g i c)', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 12.017}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on b e)\n    (on i b)\n    (clear\
  \ i)\n    (on c s2)\n    (on a c)\n    (on d a)\n    (clear d)\n    (on g s3)\n    (on f g)\n    (on\
  \ h f)\n    (clear h))\n  (:goal (and\n      (on c s1)\n      (on g c)\n      (on e s2)\n      (on f\
  \ e)\n      (on a s3)\n      (on b a)\n      (on d b)\n      (on h d)\n      (on i h))))\n"
objects: 12
