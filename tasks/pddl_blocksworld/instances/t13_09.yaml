task: pddl_blocksworld
id: t13_09
tier: 13
seed: 1320260
reference: {answer: '(move h b i)

    (move d a h)

    (move a e b)

    (move e s3 d)

    (move a b s3)

    (move b c a)

    (move c j b)

    (move j s2 c)

    (move e d j)

    (move d h s2)

    (move e j d)

    (move h i e)

    (move i k h)

    (move j c i)

    (move k f j)

    (move c b k)

    (move f g b)

    (move g s1 f)

    (move c k s1)

    (move k j c)

    (move j i g)', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 7.193}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on g s1)\n    (on f g)\n    (on k f)\n   \
  \ (on i k)\n    (clear i)\n    (on j s2)\n    (on c j)\n    (on b c)\n    (on h b)\n    (clear h)\n\
  \    (on e s3)\n    (on a e)\n    (on d a)\n    (clear d))\n  (:goal (and\n      (on c s1)\n      (on\
  \ k c)\n      (on d s2)\n      (on e d)\n      (on h e)\n      (on i h)\n      (on a s3)\n      (on\
  \ b a)\n      (on f b)\n      (on g f)\n      (on j g))))\n"
objects: 14
