task: pddl_blocksworld
id: t11_05
tier: 11
seed: 1120256
reference: {answer: '(move f h g)

    (move d e h)

    (move e s3 f)

    (move d h s3)

    (move h i d)

    (move i b h)

    (move b a i)

    (move a s1 b)

    (move e f s1)

    (move f g e)

    (move g j f)

    (move j c g)

    (move c s2 j)

    (move a b c)

    (move b i s2)

    (move i h b)

    (move h d i)

    (move d s3 h)

    (move a c s3)

    (move c j a)

    (move d h c)

    (move h i d)

    (move i b h)

    (move j g i)

    (move g f b)', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 83.408}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on a s1)\n    (on b a)\n    (on i b)\n    (on\
  \ h i)\n    (on f h)\n    (clear f)\n    (on c s2)\n    (on j c)\n    (on g j)\n    (clear g)\n    (on\
  \ e s3)\n    (on d e)\n    (clear d))\n  (:goal (and\n      (on e s1)\n      (on f e)\n      (on b s2)\n\
  \      (on g b)\n      (on a s3)\n      (on c a)\n      (on d c)\n      (on h d)\n      (on i h)\n \
  \     (on j i))))\n"
objects: 13
