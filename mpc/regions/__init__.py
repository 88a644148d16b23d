"""Regions as first-class objects: capture regions, capturable bounds, step constraint region."""

from mpc.regions.capture import capturable_limit, capturable_offsets, one_step_capture_region
from mpc.regions.step_region import RegionRecorder, RegionSnapshot, region_snapshot

__all__ = [
    "RegionRecorder",
    "RegionSnapshot",
    "capturable_limit",
    "capturable_offsets",
    "one_step_capture_region",
    "region_snapshot",
]
