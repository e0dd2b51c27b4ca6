task: pddl_blocksworld
id: t13_02
tier: 13
seed: 1320253
reference: {answer: '(move k i b)

    (move i e k)

    (move f a e)

    (move a j f)

    (move j s2 a)

    (move i k j)

    (move k b i)

    (move b c s2)

    (move c g b)

    (move k i g)

    (move i j c)

    (move j a i)

    (move k g j)

    (move g s1 k)

    (move a f s1)

    (move f e g)

    (move e d f)

    (move d h a)

    (move e f d)

    (move h s3 e)

    (move f g s3)

    (move h e f)

    (move g k e)

    (move k j g)', cost: 24.0, lower_bound: 24.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 45.847}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on g s1)\n    (on c g)\n    (on b c)\n   \
  \ (clear b)\n    (on j s2)\n    (on a j)\n    (on f a)\n    (clear f)\n    (on h s3)\n    (on d h)\n\
  \    (on e d)\n    (on i e)\n    (on k i)\n    (clear k))\n  (:goal (and\n      (on a s1)\n      (on\
  \ d a)\n      (on e d)\n      (on g e)\n      (on k g)\n      (on b s2)\n      (on c b)\n      (on i\
  \ c)\n      (on j i)\n      (on f s3)\n      (on h f))))\n"
objects: 14
