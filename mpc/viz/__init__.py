"""Seeing a MuJoCo run: offscreen video with the plan drawn in the scene, the viewer."""
