"""Analyses built on runs: push limits by bisection, the capturability ceiling, sweeps."""

from mpc.lazy import lazy_exports

# The push-limit search pulls in the whole closed loop: imported on first use.
_EXPORTS = {
    name: "mpc.analysis.push_limit"
    for name in ("PushTrial", "max_survivable_push", "survives_push")
}
__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
__all__ = sorted(_EXPORTS)
