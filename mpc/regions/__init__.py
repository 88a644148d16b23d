"""Capture regions and capturable bounds (the step constraint region, which the step
chooser samples, is :mod:`mpc.stepping.region`)."""

from mpc.regions.capture import capturable_limit, capturable_offsets, one_step_capture_region

__all__ = [
    "capturable_limit",
    "capturable_offsets",
    "one_step_capture_region",
]
