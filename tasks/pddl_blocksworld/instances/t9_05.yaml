task: pddl_blocksworld
id: t9_05
tier: 9
seed: 920256
reference: {answer: '(move a d i)

    (move d s2 a)

    (move f h s2)

    (move h b d)

    (move b s1 f)

    (move h d b)

    (move d a s1)

    (move h b d)

    (move a i b)

    (move i g h)

    (move g c i)

    (move c e g)

    (move e s3 c)

    (move a b s3)

    (move b f a)

    (move f s2 b)

    (move e c s2)

    (move f b e)

    (move c g b)

    (move g i f)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 7.831}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on h b)\n    (on f h)\n    (clear\
  \ f)\n    (on d s2)\n    (on a d)\n    (clear a)\n    (on e s3)\n    (on c e)\n    (on g c)\n    (on\
  \ i g)\n    (clear i))\n  (:goal (and\n      (on d s1)\n      (on h d)\n      (on i h)\n      (on e\
  \ s2)\n      (on f e)\n      (on g f)\n      (on a s3)\n      (on b a)\n      (on c b))))\n"
objects: 12
