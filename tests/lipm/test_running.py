"""The running orbit's closed forms against numerical integration of stance and flight."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.lipm.model import omega
from mpc.lipm.running import cp_after_flight, running_orbit
from tests.helpers import rk4_lipm

W = omega(0.85)


@settings(max_examples=12, deadline=None)
@given(
    speed=st.floats(1.0, 4.0),
    stance=st.floats(0.12, 0.35),
    flight=st.floats(0.0, 0.25),
    width=st.floats(0.0, 0.3),
)
def test_one_step_of_the_orbit_returns_to_itself(speed, stance, flight, width):
    orbit = running_orbit(speed, stance, flight, width, W)
    # Forward: at touchdown the CP is b ahead of the foot, the CoM u = b - v / w.
    # Both axes at once about a CoP at the origin (an independent RK4 on the LIPM).
    v, beta, eta = orbit.flight_speed_mps, orbit.lateral_touchdown_m, orbit.lateral_speed_mps
    (x, y), (vx, vy) = rk4_lipm(
        (orbit.forward_touchdown_m - v / W, beta - eta / W), (v, eta), (0.0, 0.0), W, stance
    )
    assert x + vx / W == pytest.approx(orbit.forward_liftoff_m, abs=1e-9)
    assert vx == pytest.approx(v, abs=1e-9)  # the same speed at lift-off: periodic
    x += vx * flight  # ballistic flight
    assert x + vx / W - orbit.stride_m == pytest.approx(orbit.forward_touchdown_m, abs=1e-9)
    # Sideways (toward the other foot's side positive): the next foot is W that way, and
    # its own inside is the other way.
    assert y + vy / W == pytest.approx(orbit.lateral_liftoff_m, abs=1e-9)
    y += vy * flight
    y_next, vy_next = -(y - width), -vy
    assert y_next + vy_next / W == pytest.approx(beta, abs=1e-9)
    assert vy_next == pytest.approx(eta, abs=1e-9)


def test_cp_after_flight_moves_with_the_com():
    cp, com, flight = 0.3, 0.1, 0.15
    v = W * (cp - com)
    assert cp_after_flight(cp, com, W, flight) == pytest.approx(com + v * flight + v / W)


def test_no_flight_is_walking_sideways():
    """With no flight the lateral touchdown offset is walking's W / (1 + E)."""
    e = math.exp(W * 0.3)
    assert running_orbit(1.0, 0.3, 0.0, 0.2, W).lateral_touchdown_m == pytest.approx(0.2 / (1 + e))
