"""Scenario.reach: the records of `ltlmp reach --format json`, key for key
and value for value, on the Panda table scene; its errors."""
import json
import os
import pathlib
import subprocess

import pytest

import ltlmp

from conftest import ROOT

KEYS = {"location", "object", "grasp", "kind", "reachable", "cause", "images", "candidates", "yaw", "approach", "text"}


def cli_reach(*args):
    exe = os.environ.get("LTLMP_CLI") or str(ROOT / "build" / "release" / "apps" / "ltlmp")
    if not pathlib.Path(exe).exists():
        pytest.skip(f"no ltlmp CLI at {exe} (CTest sets LTLMP_CLI)")
    run = subprocess.run([exe, "reach", *map(str, args), "--format", "json"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


@pytest.fixture(scope="module")
def panda_table(scenarios):
    return ltlmp.Scenario.load(scenarios / "panda_table.yaml")


def test_reach_equals_the_cli(panda_table, scenarios):
    records = panda_table.reach()
    assert records == cli_reach(scenarios / "panda_table.yaml")
    assert len(records) > 0 and all(KEYS <= set(r) for r in records)
    assert {r["location"] for r in records} == set(panda_table.locations)
    reachable = [r for r in records if r["reachable"]]
    failed = [r for r in records if not r["reachable"]]
    assert reachable and all(r["cause"] is None and r["images"] > 0 for r in reachable)
    assert all(isinstance(r["cause"], str) for r in failed)
    for r in failed:  # each cause's own keys
        if r["cause"] == "too_wide":
            assert r["width"] > r["opening"]
        if r["cause"] in ("self_collision", "collision"):
            assert len(r["contact"]) == 2
        if r["cause"] in ("approach_line", "lift_line"):
            assert 0.0 <= r["fraction"] <= 1.0 and r["how"]
        if r["cause"] == "joint_limits":
            assert all(set(l) == {"joint", "value", "lower", "upper"} for l in r["limits"])


def test_reach_of_one_location_and_object(panda_table, scenarios):
    one = panda_table.reach(location="T3", object="cup")
    assert one == cli_reach(scenarios / "panda_table.yaml", "--location", "T3", "--object", "cup")
    assert one and all(r["location"] == "T3" and r["object"] == "cup" for r in one)
    assert all(r["location"] == "U2" for r in panda_table.reach(location="U2"))


def test_reach_of_two_arms(scenarios):
    # Several arms: every record names its arm, as the CLI's do.
    path = scenarios / "two_arms" / "baxter_handoff.yaml"
    s = ltlmp.Scenario.load(path)
    records = s.reach(object=s.objects[0])
    assert records == cli_reach(path, "--object", s.objects[0])
    assert {r["arm"] for r in records} == {"left", "right"}


def test_reach_errors(panda_table, scenarios):
    with pytest.raises(ltlmp.ScenarioError, match=r"location='T9': not a location of .*panda_table.yaml \(locations: T1, T2"):
        panda_table.reach(location="T9")
    with pytest.raises(ltlmp.ScenarioError, match=r"object='mug': not an object of .* \(objects: cup, can"):
        panda_table.reach(object="mug")
    with pytest.raises(ltlmp.GeometryError, match="no `geometry:` key"):
        ltlmp.Scenario.from_dict({"name": "x", "locations": [{"name": "A"}], "objects": [], "tasks": {}}).reach()
