"""Each published format, read from a hand-made fixture file, becomes an instance with the right fields."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from csp.published.common import PublishedFormatError
from csp.tasks.blocksworld import published as blocksworld
from csp.tasks.boxlift import published as boxlift
from csp.tasks.boxnet import published as boxnet
from csp.tasks.boxnet_v2 import published as boxnet_v2
from csp.tasks.gridworld import published as gridworld
from csp.tasks.store import load_spec

DATA = Path(__file__).parent / "fixtures" / "dataset_gather"


def by_id(module) -> dict:
    reading = module.read(DATA, load_spec(module.TASK))
    assert reading.errors == []
    return {f.instance.id: f for f in reading.found}


def test_blocksworld_text_with_a_fourth_stack():
    found = by_id(blocksworld)
    inst = found["pub_5_4_3_0"].instance
    assert inst.initial == [["C"], ["A", "E"], [], ["B", "D"]]
    assert inst.goal == [["A", "B"], ["C", "D", "E"], []]
    assert inst.tier == 2 and inst.task == "blocksworld"
    assert found["pub_5_4_3_0"].source == "Blocksworld_dataset/5_4_3_0/blocksworld_task.txt"
    three = found["pub_5_3_3_0"].instance
    assert three.initial == [["B", "A"], ["E"], ["D", "C"]] and three.goal == [["A", "C"], ["B", "D"], ["E"]]
    assert three.tier == 1


@pytest.mark.parametrize(
    "text",
    ["stack1: A\n", "Initial State:\nstack2: A\nGoal State:\nstack1: A\n",
     "Initial State:\nstack1: A B\nGoal State:\nstack1: A\n", "Initial State:\nstack1: A\n\nGoal State:\nstack1:\nstack2: A\n"],
)
def test_blocksworld_malformed_text(text):
    with pytest.raises(PublishedFormatError):
        blocksworld.parse_text(text, "x", 0)


def test_boxlift_json_with_the_published_step_budget():
    found = by_id(boxlift)
    inst = found["pub_8_3_0"].instance
    assert inst.boxes == [95, 20, 61, 47, 33, 80, 15, 52] and inst.lifters == [45, 70, 58]
    # The greedy estimate by hand: {95: 0+1, 52: 2}, {80: 0+1, 47: 2}, {61: 0+1, 33: 2}, {20: 0, 15: 1}.
    assert inst.step_budget == 4 and inst.tier == 1
    assert found["pub_8_4_3"].instance.tier == 6  # (8 boxes, 4 lifters) is the sixth spec tier


@pytest.mark.parametrize("text", ['{"boxes": [10], "lifters": []}', '{"boxes": [500], "lifters": [10, 20]}',
                                  '{"boxes": [1.5], "lifters": [3]}', "[1, 2]", "not json"])
def test_boxlift_malformed_json(text):
    with pytest.raises(PublishedFormatError):
        boxlift.parse_json(text, "x", 0)


def test_boxnet_state_file_to_box_and_target_centres():
    found = by_id(boxnet)
    inst = found["pub_2_2_0"].instance
    assert (inst.rows, inst.cols, inst.tier) == (2, 2, 4)
    assert inst.boxes == {"blue": (1.5, 1.5), "red": (0.5, 0.5), "green": (0.5, 1.5)}
    assert inst.targets == {"blue": (1.5, 0.5), "red": (0.5, 1.5), "green": (1.5, 1.5)}
    # The order items are listed in does not matter: the same problem gives the same instance.
    assert found["pub_1_2_1"].instance.content_key() == found["pub_1_2_0"].instance.content_key()


@pytest.mark.parametrize("data", [{"0.5_0.5": ["box_red", "target_red"]},
                                  {"0.5_0.5": ["box_red"], "0.5_1.5": ["target_blue"]},
                                  {"0.5_0.5": ["box_red", "box_red"], "0.5_1.5": ["target_red"]},
                                  {"0.5_0.5": ["crate"], "0.5_1.5": []}])
def test_boxnet_malformed_state(data):
    with pytest.raises(PublishedFormatError):
        boxnet.parse_json(json.dumps(data), 1, 2, "x", 0)


def test_boxnet_v2_cumulative_files_give_each_sample_once():
    reading = boxnet_v2.read(DATA, load_spec("boxnet_v2"))
    ids = [f.instance.id for f in reading.found]
    assert ids == ["pub_2_6_0", "pub_2_6_1", "pub_2_8_0"]  # sample_1 is in both 2x6 files, kept once
    first = reading.found[0].instance
    assert first.initial == {"box1": "C1,1", "box2": "C2,3", "box3": "C1,6"}
    assert first.goal == {"box1": "C1,3", "box2": "C2,3", "box3": "C2,5"}
    assert reading.found[1].source == "BoxNet1_v2_dataset/question_samples_2_6_1.json#1"
    # 2x6 with 3-4 boxes is the (2, 6, 3, 5) tier; 2x8 with 3 boxes only fits (2, 8, 3, 5), not (2, 8, 4, 6).
    assert [f.instance.tier for f in reading.found] == [7, 7, 6]
    assert any("3 sample records, 2 distinct" in note for note in reading.notes)


def test_boxnet_v2_tier_of_shared_files_is_the_later_configuration():
    spec = load_spec("boxnet_v2")
    assert boxnet_v2.group_tier(spec, 2, 8, [4, 5, 5]) == 6  # both 2x8 ranges fit: the later one wrote last
    assert boxnet_v2.group_tier(spec, 2, 8, [6, 4]) == 4
    assert boxnet_v2.group_tier(spec, 9, 9, [4]) == 0


def test_boxnet_v2_conflicting_copies_of_a_sample_are_reported(tmp_path):
    folder = tmp_path / boxnet_v2.FOLDER
    folder.mkdir()
    samples = json.loads((DATA / boxnet_v2.FOLDER / "question_samples_2_6_1.json").read_text())
    (folder / "question_samples_2_6_0.json").write_text(json.dumps(samples[:1]))
    samples[0]["goal_locations"]["box1"] = "C2,1"
    (folder / "question_samples_2_6_1.json").write_text(json.dumps(samples))
    reading = boxnet_v2.read(tmp_path, load_spec("boxnet_v2"))
    assert [f.instance.id for f in reading.found] == ["pub_2_6_0", "pub_2_6_1"]
    assert reading.found[0].instance.goal["box1"] == "C1,3"
    assert len(reading.errors) == 1 and "sample_1 differs" in reading.errors[0]


def test_gridworld_sample_fields_and_tier():
    found = by_id(gridworld)
    inst = found["pub_4x4_1"].instance
    assert (inst.rows, inst.cols, inst.start) == (4, 4, "C2,3")
    assert inst.obstacles == ["C1,2", "C2,2", "C3,4", "C4,1", "C4,2"]
    assert inst.goals == ["C1,1", "C1,4", "C4,4", "C3,1"] and inst.tier == 1
    # 5x5 with 6 goals and 8 obstacles is tier 4, the 5x5 configuration the published files kept.
    assert found["pub_5x5_1"].instance.tier == 4


@pytest.mark.parametrize("change", [{"initial_robot": "C9,9"}, {"goals": "C1,1"}, {"obstacles": ["C2,3"]},
                                    {"grid": {"rows": 0, "cols": 4}}, {"goals": ["C1,1", "C1,1"]}])
def test_gridworld_malformed_sample(change):
    data = json.loads((DATA / gridworld.FOLDER / "gridworld_sample_4x4_1.json").read_text())
    data.update(change)
    with pytest.raises(PublishedFormatError):
        gridworld.parse_json(json.dumps(data), "x")
