task: pddl_blocksworld
id: t5_09
tier: 5
seed: 520260
reference: {answer: '(move b s2 a)

    (move e d s2)

    (move d s1 e)

    (move b a d)

    (move a f s1)

    (move f c b)

    (move c g a)

    (move f b c)

    (move g s3 f)

    (move b d s3)

    (move d e b)

    (move e s2 d)

    (move g f e)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.859}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on e d)\n    (clear e)\n    (on b s2)\n\
  \    (clear b)\n    (on g s3)\n    (on c g)\n    (on f c)\n    (on a f)\n    (clear a))\n  (:goal (and\n\
  \      (on a s1)\n      (on c a)\n      (on f c)\n      (clear s2)\n      (on b s3)\n      (on d b)\n\
  \      (on e d)\n      (on g e))))\n"
objects: 10
