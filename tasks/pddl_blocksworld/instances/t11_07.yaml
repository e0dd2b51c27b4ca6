task: pddl_blocksworld
id: t11_07
tier: 11
seed: 1120258
reference: {answer: '(move f e a)

    (move c h e)

    (move h s3 c)

    (move f a h)

    (move a g f)

    (move g b a)

    (move b d s3)

    (move d s2 b)

    (move g a d)

    (move a f s2)

    (move g d a)

    (move f h d)

    (move h c f)

    (move c e g)

    (move e j c)

    (move j i e)

    (move i s1 h)

    (move j e i)

    (move e c j)

    (move c g s1)

    (move g a c)

    (move e j a)', cost: 22.0, lower_bound: 22.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 15.159}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on i s1)\n    (on j i)\n    (on e j)\n    (on\
  \ f e)\n    (clear f)\n    (on d s2)\n    (on b d)\n    (on g b)\n    (on a g)\n    (clear a)\n    (on\
  \ h s3)\n    (on c h)\n    (clear c))\n  (:goal (and\n      (on c s1)\n      (on g c)\n      (on a s2)\n\
  \      (on e a)\n      (on b s3)\n      (on d b)\n      (on f d)\n      (on h f)\n      (on i h)\n \
  \     (on j i))))\n"
objects: 13
