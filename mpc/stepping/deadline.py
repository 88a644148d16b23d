"""The controller's time budget per tick: started when a tick begins, checked between
the solves of a search (touchdown times, free regions) so that a tick ends in time."""

from __future__ import annotations

import time

NS_PER_US = 1000


class TickDeadline:
    """A per-tick deadline of ``budget_us`` [us] on the monotonic clock; 0: none.

    A search asks :meth:`allows` before each solve after its first, with the time that
    solve is expected to take; when the answer is no it keeps its best answer so far and
    calls :meth:`hit` (counted once per tick in ``hits``)."""

    def __init__(self, budget_us: float) -> None:
        self.budget_us = budget_us
        self._budget_ns = round(budget_us * NS_PER_US)
        self._end_ns = 0
        self._hit_this_tick = False
        self.hits = 0  # ticks whose search the deadline cut short

    def start(self) -> None:
        """A tick begins now."""
        self._end_ns = time.perf_counter_ns() + self._budget_ns
        self._hit_this_tick = False

    def allows(self, expected_s: float) -> bool:
        """Whether a solve expected to take ``expected_s`` [s] still ends in time."""
        if self._budget_ns <= 0:
            return True
        return time.perf_counter_ns() + expected_s * 1e9 <= self._end_ns

    def hit(self) -> None:
        """The search stopped for the deadline (counted once per tick)."""
        if not self._hit_this_tick:
            self._hit_this_tick = True
            self.hits += 1
