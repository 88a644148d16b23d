"""Robot descriptions: the registered ones load and derive what they should from their
models; a bad description is exit 2 naming its file and the field."""

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from mpc.cli import main
from mpc.config.loader import load_scenario
from mpc.errors import ConfigError
from mpc.multibody.body import model_body
from mpc.robots.mjcf import contact_friction
from mpc.robots.registry import DESCRIPTION_DIR, registered_robots
from mpc.robots.robot import load_robot


def test_the_registered_robots():
    assert set(registered_robots()) >= {"biped", "quadruped", "g1", "spot"}


@pytest.mark.parametrize("name", ["biped", "quadruped", "g1", "spot"])
def test_body_is_derived_from_the_model(name):
    """Mass, CoM height and leg length come from the model; the leg is longer than the
    stance's CoM height, and the planner's feet are the model's."""
    body = model_body(name)
    robot = load_robot(name)
    assert body.mass_kg == pytest.approx(robot.multibody().total_mass_kg)
    assert 0.0 < body.com_height_m < body.leg_length_m
    if robot.layout.point_feet:
        assert body.foot_length_m == body.foot_width_m == robot.description.virtual_foot_m
        assert len(body.contact_points_m) == 2 and body.pair_reach_m > 0.0
    else:
        assert (body.foot_length_m, body.foot_width_m) == pytest.approx(
            tuple(2 * h for h in robot.layout.sole_half_m)
        )


@pytest.mark.parametrize("scenario", ["walk", "trot", "g1_walk", "spot_trot"], ids=lambda s: s)
def test_the_reach_region_holds_the_nominal_steps(scenario):
    """Each robot's own scenario: the nominal step (stride, width) from the stance foot lies
    inside its reach box, and the box inside what the legs can step (checked at load)."""
    sc = load_scenario(scenario)
    stride = sc.gait.speed_mps * sc.gait.swing_period_s
    reach = sc.robot.reach
    assert stride <= reach.forward_m
    assert reach.lateral_min_m <= sc.gait.step_width_m <= reach.lateral_max_m
    body = model_body(sc.simulator.model)
    limit = body.pair_reach_m or 2 * math.sqrt(body.leg_length_m**2 - body.com_height_m**2)
    assert reach.farthest_m() <= limit


def write_description(tmp_path: Path, base: str, change) -> Path:
    """A copy of a registered description with ``change`` applied to its data; its model
    path made absolute so the copy still finds the file."""
    data = yaml.safe_load((DESCRIPTION_DIR / f"{base}.yaml").read_text())
    if not data["model"].get("package"):
        data["model"]["file"] = str((DESCRIPTION_DIR / data["model"]["file"]).resolve())
    change(data)
    path = tmp_path / f"{base}_changed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def wrong_foot_body(d):
    d["feet"]["left"][0]["body"] = "l_foot_link"


def missing_resource(d):
    d["model"]["file"] = "mujoco/playground/assets/mujoco_menagerie/unitree_g1/g2.xml"


def missing_package(d):
    d["model"]["package"] = "no_such_robot_assets"


def front_legs_only(d):
    d["feet"]["left"] = d["feet"]["left"][:1]
    d["feet"]["right"] = d["feet"]["right"][:1]


def unknown_joint(d):
    d["standing_pose_rad"]["left_knee"] = 0.5  # the biped's is l_knee


def more_friction_than_the_feet(d):
    d.setdefault("wbc", {})["friction"] = 0.9  # Spot's feet have 0.8 on the floor


def unknown_cone(d):
    d["feet"]["contact"] = {"cone": "conical"}


def unknown_field(d):
    d["wbc"]["w_comm"] = 1.0


def one_knee_straighter(d):
    d["standing_pose_rad"]["l_knee"] = 0.6  # the left leg longer: the right foot hangs


def a_knee_past_its_range(d):
    d["standing_pose_rad"]["l_knee"] = -200.0


def a_geom_the_foot_lacks(d):
    d["feet"]["left"][0]["geoms"] = ["l_sole_typo"]


def a_capsule_foot(d):
    d["feet"]["left"][0] = {"body": "l_shin", "geoms": ["l_shin"]}


CASES = [
    ("biped", wrong_foot_body, "feet.left[0].body", "no body 'l_foot_link'"),
    ("biped", one_knee_straighter, "feet.right[0]", "feet.right[0] (geom r_sole) is "),
    ("biped", a_knee_past_its_range, "standing_pose_rad.l_knee", "outside joint 'l_knee''s range"),
    ("biped", a_geom_the_foot_lacks, "feet.left[0].geoms", "(its named geoms: l_sole)"),
    ("biped", a_capsule_foot, "feet.left[0]", "only sphere feet (a point foot) and box"),
    ("g1", missing_resource, "model.file", "no file"),
    ("g1", missing_package, "model.package", "not installed"),
    ("spot", front_legs_only, "feet", "belongs to no foot"),
    ("biped", unknown_joint, "standing_pose_rad.left_knee", "no joint"),
    ("biped", unknown_field, "wbc.w_comm", "unknown field"),
    ("spot", more_friction_than_the_feet, "wbc.friction", "more than the friction"),
    ("biped", unknown_cone, "feet.contact.cone", "'pyramidal', 'elliptic'"),
]


@pytest.mark.parametrize(
    ("base", "change", "field", "reason"), CASES, ids=[c[1].__name__ for c in CASES]
)
def test_a_bad_description_names_its_file_and_field(tmp_path, base, change, field, reason):
    path = write_description(tmp_path, base, change)
    with pytest.raises(ConfigError) as err:
        load_robot(str(path))
    assert err.value.field == field and err.value.source == str(path)
    assert reason in err.value.reason


def test_the_command_line_exits_2_before_running(tmp_path, capsys):
    path = write_description(tmp_path, "biped", wrong_foot_body)
    args = ["run", "walk", "--set", f"simulator.model={path}", "--out", str(tmp_path / "o")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "feet.left[0].body" in err
    assert not (tmp_path / "o").exists()


def test_an_unknown_model_lists_the_robots():
    with pytest.raises(ConfigError, match="biped, biped_cop, biped_low, g1, quadruped, spot"):
        load_scenario("walk", ["simulator.model=hexapod"])


def test_a_copied_description_loads_the_same_robot(tmp_path):
    """A description file of one's own (here a copy of G1's) is the same robot."""
    path = write_description(tmp_path, "g1", lambda d: None)
    mine, g1 = load_robot(str(path)), load_robot("g1")
    assert mine.layout == g1.layout
    np.testing.assert_array_equal(mine.mujoco_model().body_mass, g1.mujoco_model().body_mass)


@pytest.mark.parametrize(
    ("contact", "cone", "impratio"),
    [
        (None, mujoco.mjtCone.mjCONE_PYRAMIDAL, 1.0),  # as the G1 model file has it
        ({"cone": "elliptic", "impratio": 10.0}, mujoco.mjtCone.mjCONE_ELLIPTIC, 10.0),
        ({"cone": "pyramidal", "impratio": 4.0}, mujoco.mjtCone.mjCONE_PYRAMIDAL, 4.0),
    ],
)
def test_a_description_sets_the_friction_cone(tmp_path, contact, cone, impratio):
    """G1's model file has MuJoCo's pyramidal cone at impratio 1; a description's
    feet.contact replaces them, and the model the backend runs has what it says."""

    def with_contact(d):
        d["feet"].pop("contact", None)
        if contact is not None:
            d["feet"]["contact"] = contact

    m = load_robot(str(write_description(tmp_path, "g1", with_contact))).mujoco_model()
    assert m.opt.cone == cone and m.opt.impratio == impratio


@pytest.mark.parametrize(("priority_a", "priority_b"), [(0, 0), (1, 0), (0, 1)])
def test_contact_friction_is_the_one_mujoco_uses(priority_a, priority_b):
    xml = f"""<mujoco><worldbody>
      <geom name="floor" type="plane" size="1 1 .1" friction="0.9" priority="{priority_a}"/>
      <body pos="0 0 0.009"><freejoint/>
        <geom type="sphere" size="0.01" friction="0.4" priority="{priority_b}"/></body>
    </worldbody></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert d.ncon == 1
    assert contact_friction(m, 0, 1) == pytest.approx(d.contact.friction[0][0])
