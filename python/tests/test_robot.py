"""ltlmp.Robot on the repository's Panda (example-robot-data's URDF and
MoveIt SRDF): joints, limits, home, the end effector found, fk against an
independent URDF chain and the CLI's tool frame, ik, self-collision and the
SRDF's disabled pairs, and the errors."""
import json
import math
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import ltlmp

from conftest import ROOT

PANDA = ROOT / "data" / "robots" / "example-robot-data" / "robots" / "panda_description"
URDF = PANDA / "urdf" / "panda.urdf"
SRDF = PANDA / "srdf" / "panda.srdf"
PACKAGES = [str(ROOT / "data" / "robots")]
ARM = [f"panda_joint{i}" for i in range(1, 8)]
# The SRDF's group_state "default".
DEFAULT = [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
# The arm folded into itself: the elbow bent as far as it goes (joint 4 at
# -3.0, its limit -3.0718) lays the hand on the shoulder (link 1), a pair the
# SRDF does not disable.
FOLDED = [0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0]
FOLDED_PAIR = ("robot:panda_hand", "robot:panda_link1")


def cli():
    exe = os.environ.get("LTLMP_CLI") or str(ROOT / "build" / "release" / "apps" / "ltlmp")
    if not pathlib.Path(exe).exists():
        pytest.skip(f"no ltlmp CLI at {exe} (CTest sets LTLMP_CLI)")
    return exe


@pytest.fixture(scope="module")
def panda():
    return ltlmp.Robot(URDF, SRDF, package_path=PACKAGES)


# An independent forward kinematics: the URDF's joint origins and axes
# composed with numpy, root to `link`.
def _rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _axis_angle(axis, a):
    x, y, z = axis / np.linalg.norm(axis)
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(a) * k + (1 - math.cos(a)) * (k @ k)


def urdf_fk(values, link):
    root = ET.parse(URDF).getroot()
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    chain = []
    while link in by_child:
        chain.append(by_child[link])
        link = by_child[link].find("parent").get("link")
    t = np.eye(4)
    for j in reversed(chain):
        o = j.find("origin")
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        step = np.eye(4)
        step[:3, :3] = _rpy(*rpy)
        step[:3, 3] = xyz
        if j.get("type") in ("revolute", "continuous"):
            axis = np.array([float(v) for v in j.find("axis").get("xyz").split()])
            turn = np.eye(4)
            turn[:3, :3] = _axis_angle(axis, values.get(j.get("name"), 0.0))
            step = step @ turn
        t = t @ step
    return t


def test_the_arm_found(panda):
    assert panda.name == "arm" and panda.group == "arm" and panda.robot_name == "panda"
    assert panda.joints == ARM and panda.dof == 7
    assert panda.base_link == "panda_link0" and panda.tool_link == "panda_hand"
    assert panda.state == "default"
    np.testing.assert_allclose(panda.home, DEFAULT)
    limits = panda.limits
    assert limits.shape == (7, 2)
    np.testing.assert_allclose(limits[3], [-3.0718, -0.0698])
    np.testing.assert_allclose(limits[5], [-0.0175, 3.7525])
    assert panda.within_limits(panda.home) and not panda.within_limits([0, 0, 0, 0, 0, 0, 0])  # joint 4 < -0.0698
    assert {"panda_link0", "panda_link7", "panda_hand", "panda_leftfinger", "panda_rightfinger"} <= set(panda.links)
    assert panda.warnings == []
    assert "panda" in repr(panda) and "fingers" in repr(panda)


def test_the_effector_and_its_opening(panda):
    e = panda.effector
    assert e["kind"] == "fingers" and e["palm"] == "panda_hand"
    assert sorted(map(tuple, e["fingers"])) == [("panda_leftfinger",), ("panda_rightfinger",)]
    assert e["tool"].shape == (4, 4) and e["why"]
    # The fingers open 0.04 m each (panda_finger_joint1/2's limits), measured at the tips.
    assert panda.opening == pytest.approx(0.08, abs=1e-4)
    # The CLI's effector is the same one.
    out = json.loads(subprocess.run([cli(), "robot", str(URDF), "--srdf", str(SRDF), "--group", "arm",
                                     "--package-path", PACKAGES[0], "--format", "json"],
                                    capture_output=True, text=True, check=True).stdout)
    arm = out["arms"][0]["effector"]
    assert arm["kind"] == e["kind"] and arm["palm"] == e["palm"] and arm["why"] == e["why"]
    assert arm["max_opening"] == pytest.approx(e["max_opening"])
    # Its tool frame as scene init writes it: to 0.1 mm and 1e-4 rad.
    np.testing.assert_allclose(e["tool"][:3, 3], arm["tool"]["xyz"], atol=1e-4)
    np.testing.assert_allclose(e["tool"][:3, 2], arm["approach"], atol=1e-4)
    np.testing.assert_allclose(e["tool"][:3, 1], arm["closing"], atol=1e-4)


def test_fk_of_the_home_against_the_urdf(panda):
    values = dict(zip(ARM, DEFAULT))
    hand = urdf_fk(values, "panda_hand")
    np.testing.assert_allclose(panda.fk(panda.home, link="panda_hand"), hand, atol=1e-9)
    np.testing.assert_allclose(panda.fk(panda.home, link="panda_hand_tcp"), urdf_fk(values, "panda_hand_tcp"), atol=1e-9)
    # The tool pose: the hand's pose times the effector's tool frame.
    tool = panda.fk(panda.home)
    np.testing.assert_allclose(tool, hand @ panda.effector["tool"], atol=1e-9)
    # At the home the approach (tool z) points straight down, the tool point
    # between the fingertips, below the hand's TCP frame's origin or at it.
    np.testing.assert_allclose(tool[:3, 2], [0, 0, -1], atol=1e-4)
    tcp = urdf_fk(values, "panda_hand_tcp")
    np.testing.assert_allclose(tool[:2, 3], tcp[:2, 3], atol=1e-4)
    assert abs(tool[2, 3] - tcp[2, 3]) < 0.03
    # Any configuration, against the URDF.
    q = np.array([0.3, -0.2, 0.5, -1.9, 0.4, 1.2, -0.6])
    np.testing.assert_allclose(panda.fk(q, link="panda_hand"), urdf_fk(dict(zip(ARM, q)), "panda_hand"), atol=1e-9)


def _pose_error(a, b):
    d = a[:3, :3].T @ b[:3, :3]
    return np.linalg.norm(a[:3, 3] - b[:3, 3]), math.acos(max(-1.0, min(1.0, (np.trace(d) - 1) / 2)))


def test_ik_reproduces_fk(panda):
    rng = np.random.default_rng(3)
    lo, hi = panda.limits[:, 0], panda.limits[:, 1]
    targets = [panda.home, np.array([0.3, -0.2, 0.5, -1.9, 0.4, 1.2, -0.6])]
    while len(targets) < 6:
        q = rng.uniform(lo + 0.2, hi - 0.2)
        if not panda.in_collision(q):
            targets.append(q)
    for q in targets:
        pose = panda.fk(q)
        sol = panda.ik(pose, seed=panda.home)
        assert sol is not None, q
        position, angle = _pose_error(panda.fk(sol), pose)
        assert position < 1e-4 and angle < 1e-3
        assert panda.within_limits(sol) and not panda.in_collision(sol)
    # The same answer every call.
    np.testing.assert_array_equal(panda.ik(panda.fk(targets[2])), panda.ik(panda.fk(targets[2])))
    # Out of reach: None.
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.0, 0.5]
    assert panda.ik(far, restarts=3) is None


def test_self_collision_names_the_pair(panda):
    assert not panda.in_collision(panda.home) and panda.contacts(panda.home) == []
    assert panda.within_limits(FOLDED) and panda.in_collision(FOLDED)
    contacts = panda.contacts(FOLDED)
    assert FOLDED_PAIR in contacts or FOLDED_PAIR[::-1] in contacts, contacts
    disabled = {frozenset(p) for p in panda.disabled_pairs}
    assert frozenset(("panda_link5", "panda_link7")) in disabled  # the SRDF's "Default" pair
    for a, b in contacts:
        assert a.startswith("robot:") and b.startswith("robot:")
        assert frozenset((a[6:], b[6:])) not in disabled


def test_srdf_disabled_pairs_apply():
    # The same chain without the SRDF (found in the URDF: no group, no
    # disabled pairs, home 0 clamped into the limits). With the wrist
    # straight (joint 6 at 0) links 5 and 7 touch, a pair the SRDF disables
    # ("Default"): in contact for the bare URDF, not checked with the SRDF.
    bare = ltlmp.Robot(URDF, tool_link="panda_hand", package_path=PACKAGES)
    assert bare.joints == ARM and bare.group is None and bare.state is None and bare.disabled_pairs == []
    np.testing.assert_allclose(bare.home, [0, 0, 0, -0.0698, 0, 0, 0])
    with_srdf = ltlmp.Robot(URDF, SRDF, package_path=PACKAGES)
    straight = [0.0, -0.785398, 0.0, -2.35619, 0.0, 0.0, 0.785398]
    assert bare.contacts(straight) == [("robot:panda_link5", "robot:panda_link7")]
    assert bare.in_collision(straight)
    assert frozenset(("panda_link5", "panda_link7")) in {frozenset(p) for p in with_srdf.disabled_pairs}
    assert with_srdf.contacts(straight) == [] and not with_srdf.in_collision(straight)


def test_group_state_and_collision_options():
    r = ltlmp.Robot(URDF, SRDF, group="arm", state="default", collision="exact", package_path=PACKAGES)
    np.testing.assert_allclose(r.home, DEFAULT)
    assert not r.in_collision(r.home)
    # The exact meshes touch where the hulls do in the fold.
    assert FOLDED_PAIR in r.contacts(FOLDED)


def test_bad_input_raises_with_the_message(panda, monkeypatch):
    with pytest.raises(ValueError, match=r"q: expected 7 joint values \(panda_joint1, .*\), got .* 3 values"):
        panda.fk([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="expected 7 joint values"):
        panda.in_collision(np.zeros(8))
    with pytest.raises(ValueError, match="joint 'panda_joint2' is not finite"):
        panda.contacts([0.0, math.nan, 0, -1, 0, 1, 0])
    with pytest.raises(ValueError, match="link 'nope' is not a link of .*panda.urdf"):
        panda.fk(panda.home, link="nope")
    with pytest.raises(ValueError, match="pose: expected a 4x4"):
        panda.ik(np.eye(3))
    with pytest.raises(ValueError, match="not a rotation"):
        panda.ik(np.diag([2.0, 1.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match=r"seed: expected 7 joint values"):
        panda.ik(panda.fk(panda.home), seed=[0.0])
    with pytest.raises(ltlmp.GeometryError, match="'hand_and_nothing' is no SRDF group and no arm of .*panda.urdf"):
        ltlmp.Robot(URDF, SRDF, group="hand_and_nothing", package_path=PACKAGES)
    with pytest.raises(ltlmp.GeometryError, match="state 'nope': not a group_state of .*panda.srdf"):
        ltlmp.Robot(URDF, SRDF, state="nope", package_path=PACKAGES)
    with pytest.raises(ltlmp.GeometryError, match="tool link 'nope' is not a link of"):
        ltlmp.Robot(URDF, tool_link="nope", package_path=PACKAGES)
    with pytest.raises(ltlmp.GeometryError, match="'package://example-robot-data/.*': unknown package 'example-robot-data'"):
        monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
        ltlmp.Robot(URDF, SRDF)  # no package_path: its meshes' package is not found
    with pytest.raises(ltlmp.GeometryError, match="group 'hand' is not an arm"):
        ltlmp.Robot(URDF, SRDF, group="hand", package_path=PACKAGES)
    with pytest.raises(ltlmp.GeometryError, match="missing.urdf"):
        ltlmp.Robot(PANDA / "urdf" / "missing.urdf")
    with pytest.raises(ltlmp.GeometryError, match="missing.srdf"):
        ltlmp.Robot(URDF, PANDA / "srdf" / "missing.srdf", package_path=PACKAGES)
    with pytest.raises(ValueError, match="not both"):
        ltlmp.Robot(URDF, SRDF, group="arm", tool_link="panda_hand")
    with pytest.raises(ValueError, match="collision='fast'"):
        ltlmp.Robot(URDF, SRDF, collision="fast")
    assert issubclass(ltlmp.GeometryError, ValueError)
