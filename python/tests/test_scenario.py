"""Scenario.load and Scenario.from_dict, and the loader's messages."""
import pytest

import ltlmp

SMALL = {
    "name": "two-tables",
    "locations": [{"name": "L1", "labels": ["table"]}, {"name": "L2", "labels": ["table"]}, {"name": "L3"}],
    "objects": [{"name": "cup", "at": "L1"}],
    "robot": {"at": "L3"},
    "tasks": {"move": "F(cup@L2)", "table": "F(cup@table & !cup@L1)"},
}


def test_load_file(scenarios):
    s = ltlmp.Scenario.load(scenarios / "pr2_1.yaml")
    assert s.path.endswith("pr2_1.yaml")
    assert "drink1" in s.objects and "A1" in s.locations and "cus1" in s.labels["A1"]
    assert s.initial["drink1"] in s.locations
    assert s.tasks["phi1"] == "F(drink1@cus1)"
    assert s.has_geometry
    assert all(isinstance(a, str) and isinstance(b, str) for a, b in s.edges())


def test_from_dict():
    s = ltlmp.Scenario.from_dict(SMALL)
    assert s.path is None and s.name == "two-tables"
    assert s.objects == ["cup"] and s.locations == ["L1", "L2", "L3"]
    assert s.labels["L1"] == ["table"] and s.initial == {"cup": "L1"}
    assert not s.has_geometry
    p = ltlmp.task_plan(s, task="move")
    assert p.status == "solved" and p.steps[-1].objects["cup"] == "L2"
    p = ltlmp.task_plan(s, task="table")
    assert p.steps[-1].objects["cup"] == "L2"


def test_bad_dict_names_the_key():
    bad = dict(SMALL, objects=[{"name": "cup", "at": "L9"}])
    with pytest.raises(ltlmp.ScenarioError, match=r"objects\[0\]\.at.*L9"):
        ltlmp.Scenario.from_dict(bad)
    with pytest.raises(ltlmp.ScenarioError, match="locations"):
        ltlmp.Scenario.from_dict({"name": "x"})


def test_missing_file_is_a_scenario_error(tmp_path):
    with pytest.raises(ltlmp.ScenarioError, match="nothere.yaml"):
        ltlmp.Scenario.load(tmp_path / "nothere.yaml")
