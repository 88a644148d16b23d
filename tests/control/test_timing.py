"""Timing rules: mechanical fires on the CP, clock on the clock, both within swing limits."""

import pytest

from mpc.control.timing import ClockTiming, MechanicalTiming, SwingLimits

LIM = SwingLimits(min_swing_s=0.25, max_swing_s=0.8, latency_s=0.0)
DT = 0.003


def test_mechanical_waits_then_fires_with_exact_delay():
    rule = MechanicalTiming(LIM, DT, lead_s=0.0)
    assert rule.touchdown_delay(0.3, 0.5, time_to_threshold_s=0.1) is None
    assert rule.touchdown_delay(0.3, 0.5, time_to_threshold_s=0.002) == pytest.approx(0.002)


def test_mechanical_lead_fires_early():
    rule = MechanicalTiming(LIM, DT, lead_s=0.05)
    assert rule.touchdown_delay(0.3, 0.5, time_to_threshold_s=0.052) == pytest.approx(0.002)


def test_mechanical_respects_min_and_max_swing():
    rule = MechanicalTiming(LIM, DT, lead_s=0.0)
    # Threshold already reached at 0.1 s: contact waits for the minimum swing time.
    assert rule.touchdown_delay(0.1, 0.5, time_to_threshold_s=-0.01) is None
    assert rule.touchdown_delay(0.248, 0.5, time_to_threshold_s=-0.01) == pytest.approx(0.002)
    # CP never reaching the threshold: down by the maximum swing time.
    assert rule.touchdown_delay(0.798, 0.5, time_to_threshold_s=float("inf")) == pytest.approx(
        0.002
    )


def test_clock_ignores_cp():
    rule = ClockTiming(LIM, DT)
    assert rule.touchdown_delay(0.3, 0.5, time_to_threshold_s=0.0) is None
    assert rule.touchdown_delay(0.498, 0.5, time_to_threshold_s=5.0) == pytest.approx(0.002)
    assert rule.landing_times(0.2, 0.5, 10) == [pytest.approx(0.3)]


def test_latency_is_added():
    lim = SwingLimits(0.25, 0.8, latency_s=0.04)
    rule = MechanicalTiming(lim, DT, lead_s=0.04)
    # Contact wanted 0.041 s from now: latency 0.04 makes it due now.
    assert rule.touchdown_delay(0.4, 0.5, time_to_threshold_s=0.081) == pytest.approx(0.041)
