"""A small progress bar on stderr for runs longer than a few seconds."""

from __future__ import annotations

import sys
import time
from typing import TextIO

# Show the bar only once a run has taken this long. [s]
SHOW_AFTER_WALL_S = 2.0
# Redraw at most this often. [s]
REDRAW_PERIOD_S = 0.2
BAR_WIDTH = 30


class ProgressBar:
    """``[#####.....]  42%  8.4/20.0 s`` on one line; silent for short runs."""

    def __init__(
        self, total: float, label: str = "", unit: str = "s", stream: TextIO | None = None
    ):
        self._total = max(total, 1e-12)
        self._label = label
        self._unit = unit
        self._stream = stream or sys.stderr
        self._start = time.perf_counter()
        self._last_draw = 0.0
        self._shown = False

    def update(self, done: float) -> None:
        now = time.perf_counter()
        if now - self._start < SHOW_AFTER_WALL_S or now - self._last_draw < REDRAW_PERIOD_S:
            return
        self._last_draw = now
        self._shown = True
        frac = min(1.0, max(0.0, done / self._total))
        filled = round(frac * BAR_WIDTH)
        bar = "#" * filled + "." * (BAR_WIDTH - filled)
        self._stream.write(
            f"\r{self._label} [{bar}] {100 * frac:3.0f}%  {done:.1f}/{self._total:.1f} {self._unit}"
        )
        self._stream.flush()

    def update_count(self, done: int, total: int) -> None:
        """Progress as ``done`` of ``total`` items."""
        self._total = max(float(total), 1e-12)
        self.update(float(done))

    def close(self) -> None:
        if self._shown:
            self.update_final()

    def update_final(self) -> None:
        bar = "#" * BAR_WIDTH
        self._stream.write(
            f"\r{self._label} [{bar}] 100%  {self._total:.1f}/{self._total:.1f} {self._unit}\n"
        )
        self._stream.flush()
