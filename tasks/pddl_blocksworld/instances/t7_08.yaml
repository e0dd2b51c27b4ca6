task: pddl_blocksworld
id: t7_08
tier: 7
seed: 720259
reference: {answer: '(move c a f)

    (move e h c)

    (move h d e)

    (move a s3 h)

    (move d s2 s3)

    (move a h s2)

    (move h e d)

    (move e c h)

    (move c f e)

    (move f g c)

    (move g b f)

    (move b s1 a)

    (move g f s1)

    (move f c g)

    (move c e b)

    (move e h c)

    (move f g e)

    (move g s1 f)

    (move h d g)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 10.053}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on g b)\n    (on f g)\n    (clear\
  \ f)\n    (on d s2)\n    (on h d)\n    (on e h)\n    (clear e)\n    (on a s3)\n    (on c a)\n    (clear\
  \ c))\n  (:goal (and\n      (clear s1)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on e\
  \ c)\n      (on f e)\n      (on g f)\n      (on h g)\n      (on d s3))))\n"
objects: 11
