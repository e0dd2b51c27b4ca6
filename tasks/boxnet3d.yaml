task: boxnet3d
version: 1
description: >-
  BoxNet on a PyBullet table: 2, 3 or 6 arms in a row, each confined to its workspace region and
  the border zones shared with its neighbours, move colour boxes into same-colour bowls. Closed
  loop with perception, injected slips and re-planning; 20 seeded trials per arm count.
per_tier: 20
seed: 8300
tiers:
  - {arms: 2, boxes: 3}
  - {arms: 3, boxes: 4}
  - {arms: 6, boxes: 6}
limits:
  border_capacity: 4
  slip_prob: 0.1
  max_steps: 60
splits:
  train: {seed: 918300, per_tier: 10}
  dev: {seed: 958300, per_tier: 10}
