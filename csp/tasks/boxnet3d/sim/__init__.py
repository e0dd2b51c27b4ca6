"""BoxNet3D's PyBullet simulation: scenes, perception, execution and the closed loop."""
