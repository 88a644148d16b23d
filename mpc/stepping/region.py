"""The step constraint region at a tick (patent figure 8), as data for logs and plots.

For each candidate time to contact and each CoP in the stance foot (its corners and the
CoP applied: the fan of CP rays), the footstep that returns the CP to its target in one
step; those inside the reach range sample the step constraint region (811), their CPs at
contact the set of thresholds (814a-814b).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Protocol

from mpc.config.schema import RobotConfig
from mpc.geometry.frames import Vec2
from mpc.geometry.polygon import convex_hull
from mpc.geometry.regions import foot_polygon_world, reach_polygon_world
from mpc.lipm.estimator import CpRay
from mpc.regions.capture import one_step_capture_region
from mpc.stepping.analytic import step_candidates
from mpc.stepping.choice import DisturbedTick, StepChoice, StepRequest

# Region snapshots kept per run (one per disturbed step, for logs and figure 8).
MAX_REGION_SNAPSHOTS = 20
# Candidate touchdown times drawn in a region snapshot.
SNAPSHOT_CANDIDATES = 25


@dataclass
class RegionSnapshot:
    """The regions of one moment of a disturbed step (world frame, [m])."""

    t_s: float
    step_index: int
    stance_xy: Vec2
    stance_heading_rad: float
    cp_xy: Vec2
    cop_xy: Vec2
    reach_polygon: list[Vec2]
    foot_polygon: list[Vec2]
    capture_region: list[Vec2] | None  # one-step capture region within reach (None: empty)
    region_polygon: list[Vec2] | None  # hull of the in-region candidate footsteps
    candidates: list[dict] = field(default_factory=list)  # remaining_s, foot, threshold, in_region
    planned_xy: Vec2 = (0.0, 0.0)
    chosen_xy: Vec2 = (0.0, 0.0)
    chosen_threshold_xy: Vec2 = (0.0, 0.0)


def region_snapshot(
    t_s: float,
    step_index: int,
    request: StepRequest,
    choice: StepChoice,
    robot: RobotConfig,
    remaining_s: list[float],
    min_remaining_s: float,
) -> RegionSnapshot:
    """Regions for ``request`` over the touchdown times ``remaining_s``."""
    stance = request.stance
    foot = foot_polygon_world(robot, stance.pos_world, stance.heading_rad)
    reach = reach_polygon_world(robot.reach, stance)
    origins = [*foot.vertices, request.ray.origin]
    cands = []
    for origin in origins:
        req = replace(request, ray=CpRay(origin, request.ray.cp), remaining_s=remaining_s)
        for c in step_candidates(req, robot.reach):
            cands.append(
                {
                    "remaining_s": c.remaining_s,
                    "cop_xy": origin,
                    "foot_xy": c.ideal_world,
                    "threshold_xy": c.threshold_world,
                    "in_region": c.in_region,
                }
            )
    inside = [c["foot_xy"] for c in cands if c["in_region"]]
    hull = convex_hull(inside) if len(inside) >= 3 else []
    capture = one_step_capture_region(foot, request.ray.cp, request.w, min_remaining_s, reach)
    return RegionSnapshot(
        t_s=t_s,
        step_index=step_index,
        stance_xy=stance.pos_world,
        stance_heading_rad=stance.heading_rad,
        cp_xy=request.ray.cp,
        cop_xy=request.ray.origin,
        reach_polygon=list(reach.vertices),
        foot_polygon=list(foot.vertices),
        capture_region=list(capture.vertices) if capture else None,
        region_polygon=hull if len(hull) >= 3 else None,
        candidates=cands,
        planned_xy=request.planned.pos_world,
        chosen_xy=choice.footstep.pos_world,
        chosen_threshold_xy=choice.threshold_world,
    )


class TouchdownTimes(Protocol):
    """What a recorder needs of the timing rule (:class:`mpc.control.timing.TimingRule`)."""

    def landing_times(self, elapsed_s: float, nominal_s: float, count: int) -> list[float]: ...

    def earliest_remaining(self, elapsed_s: float) -> float: ...


class RegionRecorder:
    """The step constraint regions at the first disturbed tick of each step (up to
    MAX_REGION_SNAPSHOTS), from the ticks the controller reports."""

    def __init__(self, robot: RobotConfig, timing: TouchdownTimes) -> None:
        self._robot = robot
        self._timing = timing
        self._step = -1
        self.snapshots: list[RegionSnapshot] = []

    def observe(self, tick: DisturbedTick | None) -> None:
        """Record ``tick`` (a controller's ``disturbed_tick``) if it starts a step's record."""
        if tick is None or tick.step_index == self._step:
            return
        if len(self.snapshots) >= MAX_REGION_SNAPSHOTS:
            return
        self._step = tick.step_index
        timing = self._timing
        times = timing.landing_times(tick.elapsed_s, tick.nominal_s, SNAPSHOT_CANDIDATES)
        self.snapshots.append(
            region_snapshot(
                tick.t_s,
                tick.step_index,
                tick.request,
                tick.choice,
                self._robot,
                times,
                timing.earliest_remaining(tick.elapsed_s),
            )
        )
