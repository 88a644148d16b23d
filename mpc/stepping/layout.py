"""Named slices of a flat vector, shared by the symbolic and the numeric side.

The QP's parameters (and its decision variables) are one flat vector each. A layout
gives every block a name and a shape; CasADi builds the problem from the symbolic
blocks and the controller fills the numeric ones in place each tick.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np


@dataclass
class Layout:
    """Blocks ``name -> (offset, rows, cols)`` of a flat column vector."""

    blocks: dict[str, tuple[int, int, int]] = field(default_factory=dict)
    size: int = 0

    def add(self, name: str, rows: int, cols: int = 1) -> None:
        self.blocks[name] = (self.size, rows, cols)
        self.size += rows * cols

    def symbols(self, name: str) -> tuple[ca.SX, dict[str, ca.SX]]:
        """A symbolic vector and its blocks (``rows x cols``, column-major)."""
        vec = ca.SX.sym(name, self.size)
        parts = {
            key: ca.reshape(vec[off : off + r * c], r, c)
            for key, (off, r, c) in self.blocks.items()
        }
        return vec, parts

    def views(self, buffer: np.ndarray) -> dict[str, np.ndarray]:
        """Writable numpy views of the blocks of ``buffer`` (shape ``(cols, rows)``: one
        row per column, so ``view[j]`` is column ``j``)."""
        return {
            key: buffer[off : off + r * c].reshape(c, r) for key, (off, r, c) in self.blocks.items()
        }
