"""PyBullet simulations of the benchmark tasks (scenes, executors, perception, frames)."""
