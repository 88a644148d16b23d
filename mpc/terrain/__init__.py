"""Terrain: footholds the feet may stand on, and the layouts that generate them."""
