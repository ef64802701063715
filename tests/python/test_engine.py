"""The streaming Engine, fed the trip's epochs one by one, gives the positions match gives:
in RINEX mode and with fixes (the CLI's own SPP output read back as a fixes file); with
smooth, its smoother's epochs as they come are match's postprocessed table."""
import math

import pandas as pd
import pytest

import ommgps
from conftest import run_cli, trip_files
from test_match import values


def replay(engine, epochs):
    return [engine.push(**e) for e in epochs]


def assert_rows_equal(rows, positions):
    assert len(rows) == len(positions)
    assert list(rows[0]) == [c for c in positions.columns if c != "geometry"]
    for column in rows[0]:
        assert [r[column] for r in rows] == values(positions[column]), column


def test_engine_fed_epoch_by_epoch_equals_match(sample_trip):
    files = trip_files(sample_trip)
    positions = ommgps.match(**files, geo=False).positions
    engine = ommgps.Engine(files["route"], dtm=files["dtm"], nav=files["nav"])
    epochs = ommgps.epochs(obs=files["obs"], odometer=files["odometer"],
                           pulses_per_metre=files["pulses_per_metre"])
    rows = replay(engine, epochs)
    assert_rows_equal(rows, positions)
    assert sum(r["source"] == "gps" for r in rows) > 100


def mean_truth_error(rows, truth_csv):
    truth = pd.read_csv(truth_csv).set_index("time")
    errors = [math.hypot(r["x"] - truth.at[r["time"], "x"], r["y"] - truth.at[r["time"], "y"])
              for r in rows if r["x"] is not None]
    return sum(errors) / len(errors)


def test_engine_smooths_as_it_goes_as_match_postprocesses(sample_trip):
    files = trip_files(sample_trip)
    matched = ommgps.match(**files, geo=False)
    postprocessed = matched.postprocessed
    engine = ommgps.Engine(files["route"], dtm=files["dtm"], nav=files["nav"], smooth=True)
    causal, smoothed, lags, raw = [], [], [], []
    for e in ommgps.epochs(obs=files["obs"], odometer=files["odometer"],
                           pulses_per_metre=files["pulses_per_metre"]):
        causal.append(engine.push(**e))
        came = engine.smoothed()
        lags += [(pd.Timestamp(causal[-1]["time"]) - pd.Timestamp(r["time"])).total_seconds()
                 for r in came]
        smoothed += came
        raw += engine.raw_fixes()
        # a raw fix waits for its smoothed epoch, which gives its estimated error
        assert not raw or raw[-1]["time"] <= max((r["time"] for r in smoothed), default="")
    last = engine.finish()
    raw += engine.raw_fixes()
    # All but the last minute came during the trip, each smoother_lag_s (30 s) or more after
    # its time, within twice that.
    assert len(smoothed) > 0.9 * len(postprocessed) and len(last) > 0
    assert min(lags) >= 30.0 and max(lags) <= 60.0
    assert_rows_equal(smoothed + last, postprocessed)
    assert_rows_equal(raw, matched.raw_fixes)
    assert sum(r["estimated_error_m"] is not None for r in raw) > 0.9 * len(raw)
    # Against the simulator's truth, the smoothed track is the better one.
    assert mean_truth_error(smoothed + last, files["truth"]) < 0.9 * mean_truth_error(
        causal, files["truth"])
    assert engine.finish() == []
    with pytest.raises(ValueError):
        engine.push("2024-03-12T10:00:00", odometer_m=0.0)


def test_engine_without_smooth_smooths_nothing(sample_trip):
    files = trip_files(sample_trip)
    engine = ommgps.Engine(files["route"], dtm=files["dtm"], nav=files["nav"])
    raw = []
    for e in ommgps.epochs(obs=files["obs"], odometer=files["odometer"],
                           pulses_per_metre=files["pulses_per_metre"]):
        pushed = engine.push(**e)
        fixes = engine.raw_fixes()  # each at its push, without an estimated error
        assert [f["time"] for f in fixes] in ([], [pushed["time"]])
        raw += fixes
    assert len(raw) > 1000 and all(f["estimated_error_m"] is None for f in raw)
    assert engine.smoothed() == [] and engine.finish() == []


def test_engine_with_fixes_equals_match(sample_trip, tmp_path):
    files = trip_files(sample_trip)
    fixes = tmp_path / "fixes.csv"
    run_cli("spp", "--obs", files["obs"], "--nav", files["nav"][0], "--out", fixes)
    common = dict(route=files["route"], dtm=files["dtm"], odometer=files["odometer"],
                  pulses_per_metre=files["pulses_per_metre"])
    positions = ommgps.match(**common, fixes=str(fixes), geo=False).positions
    engine = ommgps.Engine(files["route"], dtm=files["dtm"])
    epochs = list(ommgps.epochs(fixes=str(fixes), odometer=files["odometer"],
                                pulses_per_metre=files["pulses_per_metre"]))
    assert any(e["fix"] for e in epochs) and all(e["observations"] is None for e in epochs)
    assert_rows_equal(replay(engine, epochs), positions)


def test_engine_takes_iso_times_and_refuses_time_going_back(sample_trip):
    files = trip_files(sample_trip)
    engine = ommgps.Engine(files["route"], dtm=files["dtm"])
    first = engine.push("2024-03-12T09:00:00", fix={"lat": 51.5, "lon": -0.12}, odometer_m=0.0)
    assert first["time"].startswith("2024-03-12T09:00:00") and first["source"] == "none"
    with pytest.raises(ommgps.InputError):
        engine.push("2024-03-12T08:59:59", odometer_m=0.0)
    with pytest.raises(ValueError):
        engine.push("yesterday")
