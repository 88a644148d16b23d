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


def test_each_rule_decides_its_threshold_and_the_time_to_it():
    """The clock-versus-threshold decisions live in the rule: the threshold in force, the
    CP's time to it, whether a crossing may keep the planned footstep."""
    import math

    from mpc.control.timing import Rule

    w = math.sqrt(9.81 / 0.85)
    cop, cp = (0.0, 0.0), (0.1, 0.02)
    chosen, pattern = (0.3, 0.06), (0.31, 0.05)
    mech, clock = MechanicalTiming(LIM, DT, lead_s=0.0), ClockTiming(LIM, DT)
    assert mech.follows_crossing and not clock.follows_crossing
    assert mech.threshold_in_force(chosen, pattern) == chosen
    assert clock.threshold_in_force(chosen, pattern) == pattern
    # On the ray the CP's distance from the CoP grows as e^{w t}: 0.1 -> 0.3 takes ln 3 / w.
    assert mech.time_to_threshold(cp, cop, chosen, w, None) == pytest.approx(math.log(3.0) / w)
    assert mech.time_to_threshold(cp, cop, chosen, w, 0.123) == 0.123  # a chosen time
    assert clock.time_to_threshold(cp, cop, chosen, w, 0.123) == math.inf
    assert mech.rule_in_force(kept_crossing=True) is Rule.CROSSING
    assert mech.rule_in_force(kept_crossing=False) is Rule.ADJUST
    assert clock.rule_in_force(kept_crossing=False) is Rule.CLOCK
    # Alone, from these: mechanical fires when the CP is a tick from the threshold, the
    # clock at the nominal period whatever the CP does.
    tau = mech.time_to_threshold(cp, cop, chosen, w, None)
    assert mech.touchdown_delay(0.3, 0.5, tau) is None
    assert mech.touchdown_delay(0.3, 0.5, 0.5 * DT) == pytest.approx(0.5 * DT)
    assert (
        clock.touchdown_delay(0.3, 0.5, clock.time_to_threshold(cp, cop, chosen, w, None)) is None
    )
    assert clock.touchdown_delay(0.499, 0.5, math.inf) == pytest.approx(0.001)


@pytest.mark.parametrize("name", ["mechanical", "clock"])
def test_a_high_swing_foot_is_commanded_down_as_early_as_its_descent_takes(name):
    """Both rules fire once the wanted contact is within the foot's descent time (longer
    than the robot's latency while the foot is high), with that delay, and no candidate
    landing time is sooner."""
    lim = SwingLimits(0.25, 0.8, latency_s=0.04)
    rule = MechanicalTiming(lim, DT, lead_s=0.0) if name == "mechanical" else ClockTiming(lim, DT)
    elapsed, nominal = 0.43, 0.5  # contact wanted in 0.07 s by either rule
    assert rule.touchdown_delay(elapsed, nominal, time_to_threshold_s=0.07) is None
    rule.descent_s = 0.069
    assert rule.latency_s == 0.069
    assert rule.touchdown_delay(elapsed, nominal, time_to_threshold_s=0.07) == pytest.approx(0.07)
    assert min(rule.landing_times(0.3, nominal, 5)) >= 0.069
    rule.descent_s = 0.01  # near the ground: the latency again
    assert rule.latency_s == 0.04
