task: pddl_blocksworld
id: t13_04
tier: 13
seed: 1320255
reference: {answer: '(move e b g)

    (move b d h)

    (move d s2 e)

    (move b h s2)

    (move h i d)

    (move i a h)

    (move a f i)

    (move f k b)

    (move k s1 f)

    (move a i s1)

    (move i h a)

    (move h d k)

    (move d e h)

    (move i a d)

    (move e g a)

    (move g j e)

    (move i d g)

    (move j c i)

    (move d h c)

    (move h k d)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 10.466}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 - base)\n  (:init\n    (on k s1)\n    (on f k)\n    (on a f)\n   \
  \ (on i a)\n    (on h i)\n    (clear h)\n    (on d s2)\n    (on b d)\n    (on e b)\n    (clear e)\n\
  \    (on c s3)\n    (on j c)\n    (on g j)\n    (clear g))\n  (:goal (and\n      (on a s1)\n      (on\
  \ e a)\n      (on g e)\n      (on i g)\n      (on j i)\n      (on b s2)\n      (on f b)\n      (on k\
  \ f)\n      (on c s3)\n      (on d c)\n      (on h d))))\n"
objects: 14
