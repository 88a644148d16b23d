"""How a pushed walk's CP comes back to its pattern (patent claims 2 and 9): how far the
threshold in force moved off the pattern's after the push, and how close the CP came to
the pattern's threshold at the second touchdown after it, against the same run's
unpushed scatter."""

from __future__ import annotations

import numpy as np

from mpc.run.runner import RunResult

# The window after a push in which the threshold's move is measured. [s]
UPDATE_WINDOW_S = 0.3
# Touchdowns of the start left out of the unpushed scatter. [-]
START_TOUCHDOWNS = 2


def threshold_update_and_return(result: RunResult) -> tuple[float, float, float]:
    """The largest gap between the threshold in force and the pattern's within
    ``UPDATE_WINDOW_S`` of the first push [m]; |CP - pattern threshold| at the second
    touchdown after the pushed step's [m]; and the largest such gap at the touchdowns
    before the push, but for the start's (the run's unpushed scatter) [m]."""
    log = result.log
    t = log.column("t_s")
    thr = np.c_[log.column("threshold_x_m"), log.column("threshold_y_m")]
    pattern = np.c_[log.column("pattern_threshold_x_m"), log.column("pattern_threshold_y_m")]
    push_t = result.pushes[0].t_s
    window = (t >= push_t) & (t < push_t + UPDATE_WINDOW_S)
    update = float(np.nanmax(np.linalg.norm(thr[window] - pattern[window], axis=1)))

    def off_pattern(td) -> float:
        tick = int(np.searchsorted(t, td.t)) - 2  # the pattern just before the contact
        return float(np.linalg.norm(np.asarray(td.cp_xy) - pattern[tick]))

    before = [off_pattern(td) for td in result.touchdowns[START_TOUCHDOWNS:] if td.t < push_t]
    after = [td for td in result.touchdowns if td.t > push_t]
    return update, off_pattern(after[2]), max(before)
