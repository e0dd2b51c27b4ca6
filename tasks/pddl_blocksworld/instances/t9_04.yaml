task: pddl_blocksworld
id: t9_04
tier: 9
seed: 920255
reference: {answer: '(move f e d)

    (move g i f)

    (move i s3 g)

    (move e c i)

    (move c b e)

    (move b a s3)

    (move c e b)

    (move e i a)

    (move i g e)

    (move g f c)

    (move i e g)

    (move f d i)

    (move d s1 f)

    (move e a d)

    (move a h s1)

    (move e d a)

    (move h s2 e)

    (move d f s2)

    (move f i d)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.876}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (clear d)\n    (on h s2)\n    (on\
  \ a h)\n    (on b a)\n    (on c b)\n    (on e c)\n    (on f e)\n    (clear f)\n    (on i s3)\n    (on\
  \ g i)\n    (clear g))\n  (:goal (and\n      (on a s1)\n      (on e a)\n      (on h e)\n      (on d\
  \ s2)\n      (on f d)\n      (on b s3)\n      (on c b)\n      (on g c)\n      (on i g))))\n"
objects: 12
