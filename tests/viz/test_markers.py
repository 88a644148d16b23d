"""The plan's markers over terrain: each drawn on the top of the block it belongs to."""

import mujoco
import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.control.controller import Phase
from mpc.robots.robot import load_robot
from mpc.run.runner import build_simulation, run_simulation
from mpc.viz.markers import MARKER_Z_M, POINT_RADIUS_M, draw_plan


def test_on_stairs_footprints_sit_on_their_treads_and_the_cp_on_the_stance_tread():
    sim = build_simulation(load_scenario("stairs_up"))
    run_simulation(sim, until_s=4.0)  # climbing: the stance and the plan on treads
    ctrl = sim.controller
    assert ctrl.status.phase is Phase.WALKING and ctrl.stance.height_m > 0.0
    scene = mujoco.MjvScene(load_robot("biped").mujoco_model(), maxgeom=100)
    draw_plan(scene, ctrl, [])
    geoms = [scene.geoms[i] for i in range(scene.ngeom)]
    boxes = [g for g in geoms if g.type == mujoco.mjtGeom.mjGEOM_BOX]
    spheres = [g for g in geoms if g.type == mujoco.mjtGeom.mjGEOM_SPHERE]
    # The first three planned footsteps, then the swing target.
    heights = [ps.footstep.height_m for ps in ctrl.plan[:3]] + [ctrl.status.swing_target_height_m]
    assert len(heights) == len(boxes) and len(set(heights)) > 1  # treads at several heights
    for box, height in zip(boxes, heights, strict=True):
        assert box.pos[2] == pytest.approx(height + MARKER_Z_M)
    # The CP (the first sphere) rests on the stance foot's tread.
    assert spheres[0].pos[2] == pytest.approx(ctrl.stance.height_m + MARKER_Z_M + POINT_RADIUS_M)
    assert all(np.isfinite(g.pos).all() for g in geoms)
