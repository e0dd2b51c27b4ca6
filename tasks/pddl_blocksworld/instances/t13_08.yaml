task: pddl_blocksworld
id: t13_08
tier: 13
seed: 1320259
reference: {answer: '(move a j k)

    (move d f j)

    (move f s1 a)

    (move d j s1)

    (move j h d)

    (move h b j)

    (move b s2 h)

    (move f a s2)

    (move a k b)

    (move k c f)

    (move c g a)

    (move g e k)

    (move e i g)

    (move i s3 e)

    (move c a i)

    (move a b s3)

    (move b h a)

    (move c i b)

    (move h j c)

    (move i e h)

    (move j d i)

    (move e g d)

    (move g k e)

    (move j i g)

    (move k f i)', cost: 25.0, lower_bound: 25.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 81.693}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on d f)\n    (clear d)\n  \
  \  (on b s2)\n    (on h b)\n    (on j h)\n    (on a j)\n    (clear a)\n    (on i s3)\n    (on e i)\n\
  \    (on g e)\n    (on c g)\n    (on k c)\n    (clear k))\n  (:goal (and\n      (on d s1)\n      (on\
  \ e d)\n      (on g e)\n      (on j g)\n      (on f s2)\n      (on a s3)\n      (on b a)\n      (on\
  \ c b)\n      (on h c)\n      (on i h)\n      (on k i))))\n"
objects: 14
