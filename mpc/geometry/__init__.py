"""Planar geometry: 2D frames and convex polygons (all in the ground plane)."""

from mpc.geometry.frames import from_frame, rotate, to_frame
from mpc.geometry.polygon import ConvexPolygon

__all__ = ["ConvexPolygon", "from_frame", "rotate", "to_frame"]
