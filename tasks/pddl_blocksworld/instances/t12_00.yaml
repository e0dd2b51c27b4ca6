task: pddl_blocksworld
id: t12_00
tier: 12
seed: 1220251
reference: {answer: '(move h i d)

    (move g a h)

    (move i s1 g)

    (move a c s1)

    (move c j a)

    (move f e c)

    (move i g f)

    (move j b i)

    (move e s3 j)

    (move b s4 s3)

    (move g h b)

    (move h d g)

    (move e j d)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.273}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on i s1)\n    (on h i)\n    (clear h)\n \
  \   (on d s2)\n    (clear d)\n    (on e s3)\n    (on f e)\n    (clear f)\n    (on b s4)\n    (on j b)\n\
  \    (on c j)\n    (on a c)\n    (on g a)\n    (clear g))\n  (:goal (and\n      (on a s1)\n      (on\
  \ c a)\n      (on f c)\n      (on i f)\n      (on j i)\n      (on d s2)\n      (on e d)\n      (on b\
  \ s3)\n      (on g b)\n      (on h g)\n      (clear s4))))\n"
objects: 14
