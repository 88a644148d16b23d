"""Push detection: the threshold gate, the look-ahead CP, the swing-side part, which
estimate plans."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mpc.config.schema import ControllerConfig
from mpc.control.push_detector import (
    ASSUMED_PUSH_S,
    SAMPLE_SCATTER_TIME_S,
    SAMPLE_TRUST_SIGMAS,
    PushDetector,
)
from mpc.pattern.footstep import Footstep

W = math.sqrt(9.81 / 0.85)  # [1/s]
CP = (0.3, 0.05)  # [m]


def detector(from_sample: bool = True) -> PushDetector:
    cfg = ControllerConfig(
        disturbance_threshold_mps2=5.0,
        push_lookahead_s=0.05,
        push_from_latest_sample=from_sample,
    )
    return PushDetector(cfg, W)


def test_below_the_threshold_the_cp_is_the_estimate():
    d = detector()
    assert d.update(1.0, CP, (3.0, 3.9), (3.0, 3.9)) == CP  # |a| = 4.92 < 5
    assert not d.pushed


def test_a_push_moves_the_cp_to_where_it_is_heading():
    d = detector()
    a = (6.0, -2.0)  # [m/s^2]
    got = d.update(1.0, CP, a, a)
    assert d.pushed
    # Independently: a force F / m = a acting for dt moves the CP by a dt / w.
    dt = 0.05
    assert got == pytest.approx((CP[0] + a[0] * dt / W, CP[1] + a[1] * dt / W), abs=1e-12)


@pytest.mark.parametrize("heading", [0.0, 0.7, -2.0])
def test_only_the_push_toward_the_swing_side_is_modelled(heading):
    d = detector()
    stance = Footstep((0.0, 0.0), heading, "left")  # the right foot swings: -y of the body
    c, s = math.cos(heading), math.sin(heading)
    toward_swing = (s * 8.0, -c * 8.0)  # 8 m/s^2 along the body's -y
    d.update(1.0, CP, toward_swing, toward_swing)
    assert d.swing_side_accel(stance) == pytest.approx(toward_swing, abs=1e-12)
    away = (-toward_swing[0], -toward_swing[1])
    d.update(1.01, CP, away, away)
    assert d.swing_side_accel(stance) == (0.0, 0.0)
    forward = (c * 8.0, s * 8.0)
    d.update(1.02, CP, forward, forward)
    assert d.swing_side_accel(stance) == pytest.approx((0.0, 0.0), abs=1e-12)


def test_the_modelled_push_lasts_from_when_it_was_seen():
    d = detector()
    stance = Footstep((0.0, 0.0), 0.0, "left")
    a = (0.0, -8.0)
    d.update(2.0, CP, a, a)
    d.update(2.03, CP, a, a)  # still on: seen at 2.0
    ray = d.pushed_ray((0.0, 0.0), 2.03, stance)
    assert ray.accel == pytest.approx(a)
    assert ray.push_s == pytest.approx(ASSUMED_PUSH_S - 0.03)
    # The modelled part is not also in the look-ahead shift.
    assert ray.cp == pytest.approx(CP)
    late = d.pushed_ray((0.0, 0.0), 2.0 + 2 * ASSUMED_PUSH_S, stance)
    assert late.push_s == 0.0


def test_the_filtered_estimate_gates_and_the_newest_sample_plans():
    filtered, sample = (4.0, 0.0), (20.0, 0.0)  # [m/s^2]
    d = detector()
    assert d.update(1.0, CP, filtered, sample) == CP  # a noisy sample alone is no push
    assert not d.pushed
    dt = 0.05
    filtered = (6.0, 0.0)
    got = d.update(1.003, CP, filtered, sample)
    assert d.pushed
    assert got == pytest.approx((CP[0] + sample[0] * dt / W, CP[1]), abs=1e-12)
    off = detector(from_sample=False)
    got = off.update(1.003, CP, filtered, sample)
    assert got == pytest.approx((CP[0] + filtered[0] * dt / W, CP[1]), abs=1e-12)


def test_in_noise_only_what_stands_out_of_the_scatter_plans():
    """The newest sample's scatter about the filtered estimate is learned while no push
    is on; on a push, a departure within SAMPLE_TRUST_SIGMAS of it is ignored and a large
    one is taken nearly whole."""
    rng = np.random.default_rng(3)
    d = detector()
    dt = 0.003  # [s]
    t = 0.0
    noise = rng.normal(0.0, 2.0, size=(round(20 * SAMPLE_SCATTER_TIME_S / dt), 2))
    for n in noise:  # 2 m/s^2 per axis: |d| has RMS 2 sqrt(2)
        d.update(t, CP, (0.0, 0.0), (float(n[0]), float(n[1])))
        t += dt
    assert d.sample_scatter_mps2 == pytest.approx(2.0 * math.sqrt(2.0), rel=0.1)
    sigma = d.sample_scatter_mps2
    filtered = (6.0, 0.0)  # a push is on
    dt_look = 0.05  # push_lookahead_s [s]
    small = (filtered[0] + 0.9 * SAMPLE_TRUST_SIGMAS * sigma, 0.0)
    assert d.update(t, CP, filtered, small) == pytest.approx(
        (CP[0] + filtered[0] * dt_look / W, CP[1]), abs=1e-12
    )
    big_d = 10.0 * SAMPLE_TRUST_SIGMAS * sigma
    k = 1.0 - (SAMPLE_TRUST_SIGMAS * sigma / big_d) ** 2  # 0.99
    got = d.update(t + dt, CP, filtered, (filtered[0], big_d))
    assert got == pytest.approx(
        (CP[0] + filtered[0] * dt_look / W, CP[1] + k * big_d * dt_look / W), abs=1e-12
    )
    # Pushed ticks do not teach the scatter.
    assert d.sample_scatter_mps2 == sigma
