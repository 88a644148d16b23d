"""Soak tests (slow suite, issue 11): long walks with no fall, no drift between the first
and the last 50 swings, and flat memory.

LIPM 10 min with CP noise, the MuJoCo biped 2 min, the trot 1 min. Drift compares the
mean swing duration, step length, step width and where the CP was at each touchdown
relative to the foot that landed; memory is the process's resident set, sampled through
the run after a warm-up.
"""

import itertools
import math
import os

import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.run.runner import build_simulation, run_simulation

pytestmark = pytest.mark.slow

SWINGS = 50  # compared at the start and the end
SKIP_SWINGS = 5  # the start from standing is not a steady state
WARMUP_FRACTION = 0.2  # memory is compared from here on
# Drift limits between the first and the last 50 swings.
MAX_SWING_DRIFT_FRACTION = 0.02  # of the nominal swing period [-]
MAX_STEP_DRIFT_M = 0.01  # step length and width [m]
MAX_CP_DRIFT_M = 0.01  # CP at touchdown relative to the landed foot [m]
# Memory growth after the warm-up: the per-tick timing samples (8 bytes per solve) and
# the touchdown records are all a run keeps. [MB]
MAX_MEMORY_GROWTH_MB = 15.0


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 1e6


def steps_of(touchdowns):
    """Per touchdown: swing duration, step length and width (in the landed foot's frame,
    from the previous landing), CP at contact relative to the landed foot (same frame)."""
    out = []
    for prev, td in itertools.pairwise(touchdowns):
        c, s = math.cos(td.heading_rad), math.sin(td.heading_rad)
        dx, dy = (td.actual_xy[0] - prev.actual_xy[0], td.actual_xy[1] - prev.actual_xy[1])
        px, py = (td.cp_xy[0] - td.actual_xy[0], td.cp_xy[1] - td.actual_xy[1])
        out.append(
            (
                td.swing_duration_s,
                c * dx + s * dy,
                abs(-s * dx + c * dy),
                c * px + s * py,
                abs(-s * px + c * py),
            )
        )
    return np.array(out)


def soak(name: str, overrides: list[str], duration_s: float):
    steady = [f"duration_s={duration_s}", "gait.stop_s=null", "pushes=[]"]
    sc = load_scenario(name, [*steady, *overrides])
    sim = build_simulation(sc)
    samples: list[tuple[float, float]] = []
    next_sample = [0.0]

    def sample(t_s: float) -> None:
        if t_s >= next_sample[0]:
            samples.append((t_s, rss_mb()))
            next_sample[0] += 1.0

    result = run_simulation(sim, observer=sample)
    return sc, result, np.array(samples)


def check_soak(sc, result, memory):
    assert not result.fell, result.fall_reason
    steps = steps_of(result.touchdowns)
    assert len(steps) >= SKIP_SWINGS + 2 * SWINGS
    first = steps[SKIP_SWINGS : SKIP_SWINGS + SWINGS].mean(axis=0)
    last = steps[-SWINGS:].mean(axis=0)
    drift = np.abs(last - first)
    nominal = sc.gait.swing_period_s
    assert drift[0] <= MAX_SWING_DRIFT_FRACTION * nominal, (first, last)
    assert drift[1] <= MAX_STEP_DRIFT_M and drift[2] <= MAX_STEP_DRIFT_M, (first, last)
    assert drift[3] <= MAX_CP_DRIFT_M and drift[4] <= MAX_CP_DRIFT_M, (first, last)
    after = memory[memory[:, 0] >= WARMUP_FRACTION * sc.duration_s, 1]
    growth = float(after.max() - after[0])
    assert growth <= MAX_MEMORY_GROWTH_MB, growth
    print(
        f"{sc.name}: {len(result.touchdowns)} steps; drift first->last {SWINGS} swings: "
        f"swing {1000 * drift[0]:.1f} ms, length {1000 * drift[1]:.1f} mm, width "
        f"{1000 * drift[2]:.1f} mm, CP {1000 * max(drift[3], drift[4]):.1f} mm; memory "
        f"{after[0]:.0f} -> {after.max():.0f} MB after the warm-up"
    )


def test_lipm_ten_minutes_with_cp_noise():
    noisy = ["simulator.backend=lipm", "simulator.cp_noise_std_m=0.002"]
    sc, result, memory = soak("walk", noisy, 600.0)
    check_soak(sc, result, memory)


def test_mujoco_biped_two_minutes():
    sc, result, memory = soak("walk", [], 120.0)
    check_soak(sc, result, memory)
    assert result.extra["simulator_warnings"] == {} and result.extra["wbc_failures"] == 0


def test_trot_one_minute():
    sc, result, memory = soak("trot", [], 60.0)
    check_soak(sc, result, memory)
    assert result.extra["simulator_warnings"] == {} and result.extra["wbc_failures"] == 0
