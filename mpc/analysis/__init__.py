"""Analyses built on runs: push limits by bisection."""

from mpc.analysis.push_limit import PushTrial, max_survivable_push, survives_push

__all__ = ["PushTrial", "max_survivable_push", "survives_push"]
