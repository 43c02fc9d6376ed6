"""The Python package against the command line: the same numbers for the same scenario,
the same error messages, NumPy arrays for series, batches equal to cases run alone."""

import json

import numpy as np
import pytest

import heelwave as hw
from conftest import WAVE_CASE

# A small sea for the statistics commands: 20 components, short records.
SEA_CASE = {"sea_state": {"hs_m": 4, "tp_s": 9, "component_count": 20, "seed": 3}, "heeling": {"lever_m": 0.3}}


def test_simulate_gives_the_command_lines_numbers(cli):
    code, expected, err = cli("simulate", WAVE_CASE)
    assert code == 0, err
    # Exactly the same numbers: JSON text parsed on both sides, compared as values.
    assert json.loads(hw.run_json("simulate", WAVE_CASE)) == expected
    r = hw.simulate(WAVE_CASE)
    roll = r["series"]["roll_deg"]
    assert isinstance(roll, np.ndarray) and roll.dtype == float
    assert np.array_equal(roll, np.array(expected["series"]["roll_deg"]))
    assert r["dynamic_angle_deg"] == expected["dynamic_angle_deg"]
    assert r["notes"] == expected["notes"]  # lists of text stay lists


@pytest.mark.parametrize(
    "command, scenario, options, args",
    [
        ("hydrostatics", {"hull": "box_barge"}, None, []),
        ("gz", {"loading": {"kg_m": 7.9}}, {"heel_max_deg": 60, "heel_step_deg": 5}, ["--heel-max", "60", "--heel-step", "5"]),
        ("heeling", {}, None, []),
        ("sweep", WAVE_CASE, {"from": 0.2, "to": 0.6, "step": 0.2, "full": False}, ["--crest", "0.2:0.6:0.2", "--first-swing"]),
        ("coefficients", {}, {"from": 0.5, "to": 0.7, "step": 0.1}, ["--omega", "0.5:0.7:0.1"]),
        ("gz-wave", WAVE_CASE, None, []),
        ("probability", SEA_CASE, {"onsets": 4, "seeds": 1, "record_s": 60}, ["--onsets", "4", "--seeds", "1", "--record", "60"]),
        ("roll-stats", dict(SEA_CASE, heeling={"lever_m": 0}, initial_heel_deg=3), {"seeds": 1, "record_s": 120}, ["--seeds", "1", "--record", "120"]),
    ],
)
def test_every_door_gives_the_same_numbers(cli, command, scenario, options, args):
    code, expected, err = cli(command, scenario, *args)
    assert code == 0, err
    assert hw.run(command, scenario, options, arrays=False) == expected
    # The same through JSON text in and out.
    assert json.loads(hw.run_json(command, json.dumps(scenario), json.dumps(options or {}))) == expected


def test_errors_raise_with_the_command_lines_message(cli):
    for scenario in ({"loading": {"kg_m": 40}}, {"loading": {"kg": 7}}, {"wave": {"steepness": 0.2}}):
        code, _, err = cli("simulate", scenario)
        assert code == 1
        with pytest.raises(hw.HeelwaveError) as e:
            hw.simulate(scenario)
        assert "heelwave: error: " + str(e.value) == err.strip()
    with pytest.raises(hw.HeelwaveError, match="option `command` = simulat"):
        hw.run("simulat")
    with pytest.raises(hw.HeelwaveError, match=r"option `options \(crest.to\)` = 0.2"):
        hw.sweep({}, {"from": 0.5, "to": 0.2})
    with pytest.raises(TypeError):
        hw.simulate([1, 2])
    assert issubclass(hw.HeelwaveError, ValueError)


def test_arrays_keep_nulls_as_nan_and_flags_as_booleans():
    r = hw.to_arrays({"a": [1.5, None], "b": [True, False], "c": [[1, 2], [3, 4]], "d": ["x"], "e": []})
    assert np.isnan(r["a"][1]) and r["a"][0] == 1.5
    assert r["b"].dtype == bool
    assert r["c"].shape == (2, 2)
    assert r["d"] == ["x"]
    assert r["e"].shape == (0,)


def test_a_batch_equals_its_cases_run_alone_and_a_session_shares_the_setup():
    cases = [
        {"id": "a", "scenario": WAVE_CASE},
        {"id": "b", "scenario": dict(WAVE_CASE, heeling={"lever_m": 0.45, "crest_position": 0.75})},
        {"id": "bad", "scenario": {"loading": {"kg_m": 40}}},
        {"id": "g", "command": "heeling", "grid": [{"field": "scenario.loading.kg_m", "values": [7.5, 7.6]}]},
    ]
    out = hw.batch(cases, threads=2)
    assert [o["id"] for o in out] == ["a", "b", "bad", "g/0", "g/1"]
    assert out[0]["result"] == hw.run("simulate", cases[0]["scenario"], arrays=False)
    assert out[1]["result"] == hw.run("simulate", cases[1]["scenario"], arrays=False)
    assert out[2]["ok"] is False and "above the deck" in out[2]["error"]
    assert out[4]["set"] == {"scenario.loading.kg_m": 7.6}
    assert out[4]["result"] == hw.run("heeling", {"loading": {"kg_m": 7.6}}, arrays=False)
    s = hw.Session()
    first = s.run("simulate", cases[0]["scenario"], arrays=False)
    second = s.run("simulate", cases[1]["scenario"], arrays=False)
    assert (first, second) == (out[0]["result"], out[1]["result"])
    # One ship: one set of statics, one source, one set of coefficients for one wave.
    assert s.counts() == {"files": 0, "statics": 1, "sources": 1, "coefficients": 1, "memory_fits": 0}
    assert [c["id"] for c in hw.expand(cases[3])] == ["g/0", "g/1"]
    assert hw.version() == hw.__version__ and "simulate" in hw.commands()


def test_a_probability_campaign_gives_a_table_with_a_column_per_threshold():
    import heelwave.campaign as hc

    line = {
        "id": "hs",
        "command": "probability",
        "scenario": SEA_CASE,
        "options": {"onsets": 4, "seeds": 1, "record_s": 60, "thresholds_deg": [15]},
        "grid": [{"field": "scenario.sea_state.hs_m", "values": [2, 4]}],
    }
    out = hw.batch([line], threads=2)
    assert [o["ok"] for o in out] == [True, True], out
    table = hc.to_frame(out, fields=["exceedance", "slot_s"])
    assert list(table["scenario.sea_state.hs_m"]) == [2, 4]
    for i, o in enumerate(out):
        # Each case's line equals the case run alone, and each threshold is a column.
        alone = hw.run("probability", dict(SEA_CASE, sea_state=dict(SEA_CASE["sea_state"], hs_m=[2, 4][i])), line["options"], arrays=False)
        assert o["result"] == alone
        for e in alone["exceedance"]:
            for part in ("probability", "lower", "upper", "threshold_deg"):
                assert table[f"exceedance.{e['name']}.{part}"][i] == e[part]
    assert {"exceedance.15°.probability", "exceedance.deck edge.upper", "exceedance.40°.lower"} <= set(table.columns)


def test_every_command_of_the_table_has_its_function():
    # hw.commands() is the Rust command table's list (src/commands/); each has a function.
    for name in hw.commands():
        assert callable(getattr(hw, name.replace("-", "_"))), name
    assert "criteria" in hw.commands()
    r = hw.criteria({"mesh": "coarse"})
    assert len(r["rows"]) > 0 and "all_pass" in r
