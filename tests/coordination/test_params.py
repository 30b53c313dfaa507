"""The one parameter table feeds the configs, the scenario validator, the sweep and the docs."""

import dataclasses
from pathlib import Path

import pytest

from coordination.brain import BrainConfig
from coordination.params import BY_NAME, PARAMS, RETIRED, SECTIONS, markdown, section, with_docs
from coordination.sim.network import NetworkConfig
from coordination.sim.perception import PerceptionConfig

ROOT = Path(__file__).resolve().parents[2]


def test_names_are_unique_and_sections_known():
    assert len(BY_NAME) == len(PARAMS)
    assert {p.section for p in PARAMS} <= set(SECTIONS)
    assert not RETIRED.keys() & BY_NAME.keys()


@pytest.mark.parametrize("config, sec", [(BrainConfig, "brain"), (PerceptionConfig, "perception")])
def test_a_config_has_one_field_per_row_of_its_section_with_the_table_default(config, sec):
    fields = {f.name: f.default for f in dataclasses.fields(config)}
    for p in section(sec):
        assert fields[p.name] == p.default


def test_the_network_rows_are_network_config_fields_with_the_same_defaults():
    defaults = NetworkConfig()
    for p in section("network"):
        assert getattr(defaults, p.name) == p.default


def test_the_chaser_rows_are_the_brain_default_thresholds():
    t = BrainConfig().chaser_thresholds
    assert (t.epsilon, t.delta, t.lambda_) == tuple(
        BY_NAME[n].default for n in ("epsilon", "delta", "lambda")
    )


def test_a_row_checks_values_by_its_range():
    p = BY_NAME["mate_timeout_s"]
    assert p.check(3) == 3.0 and type(p.check(3)) is float
    with pytest.raises(ValueError, match="> 0"):
        p.check(0)
    with pytest.raises(ValueError, match="did you mean 'nearest'"):
        BY_NAME["decider"].check("nearst")
    assert BY_NAME["budget"].check(None) is None
    with pytest.raises(ValueError, match="whole number of messages"):
        BY_NAME["budget"].check(1.5)


def test_the_docs_parameter_section_is_current():
    text = (ROOT / "docs" / "parameters.md").read_text(encoding="utf-8")
    assert markdown() in text
    assert with_docs(text) == text
    for p in PARAMS:
        assert f"| `{p.name}` |" in text
