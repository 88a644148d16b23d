"""The per-tick time-series log: one row per control tick, columns documented here.

Written as ``timeseries.csv`` (a header line, then one row per tick). NaN marks a
quantity that does not exist at that tick (no threshold while standing, say).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

# Codes of the ``phase`` column.
STANDING_CODE, INITIATING_CODE, WALKING_CODE, FLIGHT_CODE = 0.0, 1.0, 2.0, 3.0

# (name, description). Positions are world frame.
COLUMNS: tuple[tuple[str, str], ...] = (
    ("t_s", "time [s]"),
    ("com_x_m", "CoM x [m]"),
    ("com_y_m", "CoM y [m]"),
    ("com_vx_mps", "CoM velocity x [m/s]"),
    ("com_vy_mps", "CoM velocity y [m/s]"),
    ("cp_x_m", "true capture point x [m]"),
    ("cp_y_m", "true capture point y [m]"),
    ("cp_meas_x_m", "measured capture point x (with noise) [m]"),
    ("cp_meas_y_m", "measured capture point y [m]"),
    ("cp_est_x_m", "CP the controller plans with (estimate; ahead during a push) x [m]"),
    ("cp_est_y_m", "CP the controller plans with, y [m]"),
    ("cop_x_m", "applied centre of pressure x [m]"),
    ("cop_y_m", "applied centre of pressure y [m]"),
    ("threshold_x_m", "threshold the timing fires on, x [m]"),
    ("threshold_y_m", "threshold y [m]"),
    ("pattern_threshold_x_m", "pattern's nominal threshold theta_0, x [m]"),
    ("pattern_threshold_y_m", "pattern's nominal threshold theta_0, y [m]"),
    ("swing_target_x_m", "swing foot target x [m]"),
    ("swing_target_y_m", "swing foot target y [m]"),
    ("time_to_threshold_s", "predicted time until the CP reaches the threshold [s]"),
    ("phase", "0 standing, 1 initiating, 2 walking (a running stance), 3 flight"),
    ("stance", "-1 double support, 0 left stance, 1 right stance"),
    ("step_index", "index of the step being swung (-1 before the first)"),
    ("swing_elapsed_s", "time since lift-off [s]"),
    ("push_fx_n", "push force x [N]"),
    ("push_fy_n", "push force y [N]"),
    ("rule", "how the threshold was found: 0 none, 1 crossing, 2 adjusted, 3 clock"),
    ("controller_us", "controller's wall time this tick: timing, step chooser/MPC, CoP law [us]"),
    ("ground_cop_x_m", "CoP of the ground's contact forces x (MuJoCo; the LIPM: applied) [m]"),
    ("ground_cop_y_m", "CoP of the ground's contact forces y [m]"),
    ("cmp_x_m", "centroidal moment pivot of the contact forces and the CoM, x [m]"),
    ("cmp_y_m", "centroidal moment pivot y [m]"),
)
COLUMN_NAMES = tuple(name for name, _ in COLUMNS)
COLUMN_INDEX = {name: i for i, name in enumerate(COLUMN_NAMES)}


class TimeSeriesLog:
    """Preallocated table of ``capacity`` rows."""

    def __init__(self, capacity: int) -> None:
        self._data = np.full((capacity, len(COLUMNS)), np.nan)
        self._n = 0

    def append(self, row: tuple[float, ...]) -> None:
        self._data[self._n] = row
        self._n += 1

    @property
    def data(self) -> np.ndarray:
        """``(rows, columns)`` view of what was logged."""
        return self._data[: self._n]

    def column(self, name: str) -> np.ndarray:
        return self.data[:, COLUMN_INDEX[name]]

    def write_csv(self, path: Path) -> None:
        np.savetxt(
            path, self.data, delimiter=",", header=",".join(COLUMN_NAMES), comments="", fmt="%.9g"
        )


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """A ``timeseries.csv`` as a dict of columns."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.asarray(data[name], dtype=float) for name in data.dtype.names or ()}
