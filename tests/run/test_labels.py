"""Method labels and the composed conf/method entries are those the hand-written YAML reader made before Hydra composed them."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
import yaml

from csp.conf import CONF_DIR, RUN_KEYS
from csp.run.compose import compose_settings, method_entry
from csp.run.labels import changed_settings, method_label

RECORDED = json.loads((Path(__file__).parent / "data" / "method_labels.json").read_text())


def _digest(path: Path) -> str:
    """A conf/method file's content, comments and layout aside."""
    return hashlib.sha256(json.dumps(yaml.safe_load(path.read_text()), sort_keys=True).encode()).hexdigest()


def _unchanged() -> list[str]:
    """The conf/method entries whose file says what it said when the labels were recorded."""
    return [name for name, digest in RECORDED["files"].items()
            if (path := CONF_DIR / "method" / f"{name}.yaml").is_file() and _digest(path) == digest]


def _cases(name: str, entry: dict) -> dict[str, str]:
    """Each recorded case of one entry, labelled now (the recording made the same cases)."""
    labels = {name: method_label(entry),
              f"{name} composed": method_label(compose_settings("+task=gridworld", f"method={name}").method.params()),
              f"{name} program": method_label(entry, program_tag="gepa@ff"),
              f"{name} kind only": method_label({"name": name, "kind": entry.get("kind", name)})}
    changed = changed_settings(entry)
    if changed:
        labels[f"{name} ignore first"] = method_label(entry, ignore={next(iter(changed))})
    for key, value in entry.items():
        if key in RUN_KEYS:
            continue
        new = (not value) if isinstance(value, bool) else (value + 1 if isinstance(value, int) else "other")
        labels[f"{name} {key}"] = method_label({**entry, key: new})
        labels[f"{name} {key} program"] = method_label({**entry, key: new}, program_tag="bootstrap@0123abcd")
    return labels


def test_the_recording_covers_the_shipped_methods():
    """Nearly every shipped conf/method entry is still the file the labels were recorded from (else the test checks little)."""
    assert len(_unchanged()) >= len(RECORDED["files"]) - 2 >= 14


@pytest.mark.parametrize("name", _unchanged())
def test_hydra_composes_each_entry_as_the_hand_merge_did(name):
    assert method_entry(name) == RECORDED["entries"][name]


@pytest.mark.parametrize("name", _unchanged())
def test_every_label_of_an_entry_is_byte_identical(name):
    now = _cases(name, method_entry(name))
    recorded = {case: label for case, label in RECORDED["labels"].items() if case == name or case.startswith(name + " ")}
    assert now == recorded


def test_an_unknown_entry_is_empty_and_a_copy_is_the_callers():
    assert method_entry("no_such_method") == {}
    mine = method_entry("csp")
    mine["max_rounds"] = 99
    assert method_entry("csp")["max_rounds"] == 3


def test_composing_inside_a_running_hydra_leaves_it_as_it_was(tmp_path):
    """A sweep's job names its method while Hydra runs it: the composition must not clear the sweep's Hydra."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from csp.run.compose import conf_composer

    (tmp_path / "outer.yaml").write_text("outer: 1\n")
    with initialize_config_dir(config_dir=str(tmp_path), version_base="1.3"):
        outer = GlobalHydra.instance().hydra
        with conf_composer():
            assert compose(config_name="method/csp_no_checker").method.use_checker is False
        assert GlobalHydra.instance().hydra is outer and compose(config_name="outer").outer == 1
