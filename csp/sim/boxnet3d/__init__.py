"""BoxNet in 3D: a PyBullet table with arms in a row, colour boxes and bowls, closed-loop trials.

Modules: `layout` (pure geometry of arms, regions and border zones), `scene` (the PyBullet
world), `executor` (pick-and-place by IK and a grasp constraint, with slips), `perception`
(state or RGB-D camera to positions), `frames` (PNG/GIF frames by TinyRenderer), `loop`
(`run_trial`). Nothing here imports pybullet until `scene` is imported.
"""
