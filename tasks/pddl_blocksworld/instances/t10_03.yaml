task: pddl_blocksworld
id: t10_03
tier: 10
seed: 1020254
reference: {answer: '(move g f a)

    (move f e c)

    (move e s1 f)

    (move d i s1)

    (move g a d)

    (move i s2 g)

    (move e f s2)

    (move f c e)

    (move c h i)

    (move h s3 f)

    (move a b s3)

    (move b s4 a)

    (move c i b)

    (move i g c)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.447}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (on f e)\n    (on g f)\n    (clear\
  \ g)\n    (on i s2)\n    (on d i)\n    (clear d)\n    (on h s3)\n    (on c h)\n    (clear c)\n    (on\
  \ b s4)\n    (on a b)\n    (clear a))\n  (:goal (and\n      (on d s1)\n      (on g d)\n      (on e s2)\n\
  \      (on f e)\n      (on h f)\n      (on a s3)\n      (on b a)\n      (on c b)\n      (on i c)\n \
  \     (clear s4))))\n"
objects: 13
