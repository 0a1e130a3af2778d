"""tools/design_study.py on a small sweep through a dask LocalCluster.

Seven S1 runs: the set pressures p_set = 50, 100, 200 and 315 bar (the FMU solves yo from each,
and the row holds it; the cracking pressure must rise with it), one with a rejected parameter
(cy < 0: fmi2Error, the row keeps the FMU's message), one at the defaults (p_set = 100 bar;
cy = 21 N s/m), and the defaults' precompression set by the screw route (set_by_screw, yo_screw
at its start value, the default p_set's yo): the same valve by the other route.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

pytest.importorskip("dask.distributed")

import design_study  # noqa: E402
import util  # noqa: E402

SETTINGS = [50, 100, 200, 315]  # [bar]


@pytest.fixture(scope="module")
def sweep(fmu_path):
    plan = [{"p_set": s * util.BAR, "cy": util.CY} for s in SETTINGS]
    plan.append({"p_set": util.P_SET, "cy": -5.0})  # invalid: cy must be >= 0
    plan.append({"p_set": util.P_SET, "cy": util.CY})
    plan.append({"set_by_screw": True, "yo_screw": yo_screw_start(fmu_path), "cy": util.CY})
    rows = design_study.sweep(plan, fmu=fmu_path, n_workers=2, progress=False)
    return plan, rows


def yo_screw_start(fmu_path):
    from fmpy import read_model_description

    (v,) = [v for v in read_model_description(fmu_path).modelVariables if v.name == "yo_screw"]
    return float(v.start)


def test_every_run_is_a_row_in_plan_order(sweep):
    plan, rows = sweep
    assert len(rows) == len(plan)
    for i, (p, r) in enumerate(zip(plan, rows)):
        assert r["run"] == i
        assert all(r[k] == v for k, v in p.items()), (p, r)


def test_the_invalid_parameter_is_an_error_row_with_the_message(sweep):
    _, rows = sweep
    bad = rows[4]
    assert bad["status"] == "error"
    assert "cy" in bad["error"] and "fmi2SetReal" in bad["error"], bad["error"]
    assert all(np.isnan(bad[f]) for f in ("p_crack", "p_rated", "overshoot"))
    assert [r["status"] for i, r in enumerate(rows) if i != 4] == ["ok"] * 6


def test_cracking_pressure_rises_with_the_set_pressure(sweep):
    """The pilot spring sets the pressure: the solved yo rises with p_set, each step of p_set
    shows as more than 40 % of itself in the cracking pressure, and its slope over the solved yo
    lies within 30 % of ky / aP0 = 36.6 bar/mm. Not closer: S1 reads the cracking point on the
    1 ms grid while P rises fast (up to B Qp / V = 70 bar/ms once the DCV is shut), so it lies
    above the static pilot balance, the more the higher the setting."""
    plan, rows = sweep
    pc = [rows[i]["p_crack"] for i in range(4)]
    yo = [rows[i]["yo"] for i in range(4)]
    print("solved yo [mm] at p_set", SETTINGS, "bar:", [round(v * 1e3, 5) for v in yo])
    assert np.all(np.diff(yo) > 0), yo
    print("p_crack - pilot balance ky yo / aP0 [bar]:",
          [round((p - util.pilot_balance(v)) / 1e5, 2) for p, v in zip(pc, yo)])
    print("p_crack [bar] at the settings", SETTINGS, "bar:", [round(p / 1e5, 2) for p in pc])
    step = [rows[i]["p_crack_step"] for i in range(4)]
    print("p_crack_step [bar]:", [round(p / 1e5, 2) for p in step])
    # the resolution is the last sample's rise: positive, and at most B Qp / V over 1 ms
    from fmpy import read_model_description

    st = {v.name: float(v.start) for v in read_model_description(str(util.FMU)).modelVariables
          if v.type == "Real" and v.start is not None}
    assert all(0 < s < st["B"] * util.QP / st["V"] * 1e-3 for s in step), step
    assert all(np.isfinite(pc))
    steps = np.diff(SETTINGS) * util.BAR
    assert all(b - a > 0.4 * ds for a, b, ds in zip(pc, pc[1:], steps)), pc
    slope, ref = np.polyfit(yo, pc, 1)[0], util.KY / util.ap0()
    print(f"slope {slope * util.MM / util.BAR:.2f} bar/mm, ky/aP0 = {ref * util.MM / util.BAR:.2f} bar/mm")
    assert 0.7 * ref < slope < 1.3 * ref, slope


def test_defaults_match_the_pinned_s1_figures(sweep):
    """The defaults' row: relieving at S1's pinned pressure (tests/pinned/s1_default.json,
    0.5 %), above the cracking pressure as far as the 1 ms grid resolves it, a pilot that settles
    (no chatter), 2 % settled within 50 ms. The grid sees the pilot lift at the first sample with
    y > 1 um (p_crack), while P rises by p_crack_step per sample (23 bar at the defaults): the
    cracking pressure lies between the sample before (p_crack - p_crack_step) and p_crack, and
    the relief pressure must lie above that lower bound (the sampled p_crack itself is above the
    relief pressure at the defaults, so the override figure is negative there)."""
    _, rows = sweep
    r = rows[5]
    print(f"p_rated {r['p_rated'] / 1e5:.2f} bar, p_crack {r['p_crack'] / 1e5:.2f} bar, "
          f"p_crack_step {r['p_crack_step'] / 1e5:.2f} bar, override {r['override'] / 1e5:.2f} bar")
    # util.S1_P_SS is a regression pin (the model's own S1 figure; docs/CLAIMS.md)
    assert abs(r["p_rated"] - util.S1_P_SS) < 0.005 * util.S1_P_SS, r["p_rated"]
    assert r["p_rated"] > r["p_crack"] - r["p_crack_step"]
    assert r["override"] == pytest.approx(r["p_rated"] - r["p_crack"])
    assert r["chatter"] is False or r["chatter"] == False  # noqa: E712
    assert 0.0 < r["t_settle"] < 0.05


def test_the_screw_route_gives_the_same_valve(sweep):
    """The defaults' precompression set by the screw (yo_screw's start value is the default
    p_set's solved yo) gives the defaults' figures: the routes differ only in how yo is found."""
    _, rows = sweep
    a, b = rows[5], rows[6]
    print(f"yo: by p_set {a['yo'] * 1e3:.9f} mm, by the screw {b['yo'] * 1e3:.9f} mm")
    assert abs(a["yo"] - b["yo"]) <= 1e-12, (a["yo"], b["yo"])
    for name in ("p_crack", "p_rated", "p_peak"):
        assert abs(a[name] - b[name]) < 0.001e5, (name, a[name], b[name])
    assert abs(a["t_settle"] - b["t_settle"]) < 1e-9 and a["chatter"] == b["chatter"]


def test_table_and_plots_are_written(sweep, tmp_path):
    _, rows = sweep
    written = design_study.write_table(rows, ["p_set", "cy"], tmp_path)
    with open(tmp_path / "design_study.csv") as fh:
        table = list(csv.DictReader(fh))
    assert len(table) == len(rows)
    assert table[4]["status"] == "error" and "cy" in table[4]["error"]
    # the solved precompression is a column: what each p_set meant for the spring [m]
    assert float(table[1]["yo"]) == pytest.approx(rows[1]["yo"], rel=1e-12)
    pngs = design_study.plot_figures(rows[:6], ["p_set", "cy"], tmp_path)
    assert all(p.is_file() and p.stat().st_size > 0 for p in [*written, *pngs])


def test_plans():
    assert design_study.parse_grid("p_set=50e5:200e5:4") == ("p_set", pytest.approx([50e5, 100e5, 150e5, 200e5]))
    assert design_study.parse_grid("yo_screw=1e-3:4e-3:4") == ("yo_screw", pytest.approx([1e-3, 2e-3, 3e-3, 4e-3]))
    assert design_study.parse_grid("V2=1e-6,2e-6") == ("V2", [1e-6, 2e-6])
    assert len(design_study.grid_plan([("a", [1, 2]), ("b", [3, 4, 5])])) == 6
    a = design_study.lhs_plan(50, [("d1", 0.6e-3, 1.4e-3), ("p_set", 50e5, 315e5)], seed=3)
    b = design_study.lhs_plan(50, [("d1", 0.6e-3, 1.4e-3), ("p_set", 50e5, 315e5)], seed=3)
    assert a == b  # seeded
    for name, lo, hi in [("d1", 0.6e-3, 1.4e-3), ("p_set", 50e5, 315e5)]:
        u = (np.array([p[name] for p in a]) - lo) / (hi - lo)
        # one sample in each of the 50 strata
        assert sorted(np.floor(u * 50).astype(int)) == list(range(50))


def test_a_study_speaks_p_set_and_the_screw(fmu_path):
    """The names a study may sweep and fix: p_set and the other parameters; yo (calculated) is
    refused with the two routes named; yo_screw needs set_by_screw=true; Booleans are fixed, not
    swept; --set reads a Boolean as one."""
    types = design_study.parameter_types(fmu_path)
    assert types["set_by_screw"] == "Boolean" and types["p_set"] == "Real" and "yo" not in types
    assert design_study.check_plan_names(["p_set"], {"cy": 25.0}, types) == []
    assert design_study.check_plan_names(["yo_screw"], {"set_by_screw": True}, types) == []
    (msg,) = design_study.check_plan_names(["yo"], {}, types)
    assert "p_set" in msg and "set_by_screw" in msg and "yo_screw" in msg, msg
    (msg,) = design_study.check_plan_names(["yo_screw"], {}, types)
    assert "set_by_screw=true" in msg, msg
    (msg,) = design_study.check_plan_names(["p_set"], {"set_by_screw": True}, types)
    assert "ignored" in msg, msg
    (msg,) = design_study.check_plan_names(["set_by_screw"], {}, types)
    assert "Boolean" in msg, msg
    (msg,) = design_study.check_plan_names(["no_such"], {}, types)
    assert "no_such" in msg, msg
    assert design_study.parse_value("set_by_screw", "true", types) is True
    assert design_study.parse_value("set_by_screw", "0", types) is False
    assert design_study.parse_value("p_set", "2e7", types) == 2e7
    with pytest.raises(ValueError):
        design_study.parse_value("set_by_screw", "maybe", types)
    with pytest.raises(SystemExit):  # argparse's error: the command line refuses yo
        design_study.main(["--grid", "yo=1e-3,2e-3", "--fmu", fmu_path, "--no-plots"])


@pytest.fixture(scope="module")
def engines(fmu_path):
    """The same plan through both engines: the defaults (p_set = 100 bar), two designs moved out
    of the defaults' windows of docs/defaults.md so that the pilot chatters (the added pilot
    damping cy below its window, 5 N s/m, where the pilot mode is unstable; the orifice pair
    with d1 above its window and a narrow d2, 1.1 and 0.8 mm, which leaves the pilot mode poorly
    damped), a rejected parameter, and the first chattering design set by p_set. A valve whose
    steady state at Q_set is unstable has no set pressure (it chatters there): the FMU refuses
    that p_set at initialisation, so the chattering designs keep the defaults' precompression
    by the screw route (yo_screw's start value is the default p_set's yo)."""
    yo = yo_screw_start(fmu_path)
    plan = [{"p_set": util.P_SET}, {"cy": 5.0, **util.screw(yo)},
            {"d1": 1.1e-3, "d2": 0.8e-3, **util.screw(yo)}, {"cy": -5.0}, {"cy": 5.0}]
    fast = design_study.sweep(plan, fmu=fmu_path, n_workers=2, progress=False, engine="fast")
    ref = design_study.sweep(plan, fmu=fmu_path, n_workers=2, progress=False, engine="fmpy")
    return plan, fast, ref


def test_fast_engine_gives_the_figures_of_simulate_fmu(engines):
    """tools/s1_runner.py against fmpy's simulate_fmu: pressures within 0.01 bar (the tolerance
    of tests/python/test_s1.py between fmpy and the Rust-level S1), the settling time on the
    same 1 ms sample, the same chatter flags; a settling pilot's lift to 1 nm. The two differ
    only in how often the inputs are set (fmpy sets them before every step), which changes the
    integrator's step sequence; a chattering pilot amplifies that a little."""
    plan, fast, ref = engines
    assert [r["status"] for r in fast] == [r["status"] for r in ref] == ["ok", "ok", "ok", "error", "error"]
    assert "cy" in fast[3]["error"] and "fmi2SetReal" in fast[3]["error"], fast[3]["error"]
    for r in (fast[4], ref[4]):  # no set pressure where the valve chatters at Q_set
        assert "fmi2ExitInitializationMode" in r["error"] and "p_set" in r["error"], r["error"]
        assert "unstable" in r["error"], r["error"]
    assert [r["chatter"] for r in fast[:3]] == [r["chatter"] for r in ref[:3]] == [False, True, True]
    for f, r in zip(fast[:3], ref[:3]):
        print(", ".join(f"{n} {f[n] / 1e5:.4f} / {r[n] / 1e5:.4f} bar" for n in ("p_crack", "p_rated", "p_peak"))
              + f"; y_std {f['y_std'] * 1e6:.3f} / {r['y_std'] * 1e6:.3f} um (fast / fmpy)")
        for name in ("p_crack", "p_rated", "p_peak", "override"):
            assert abs(f[name] - r[name]) < 0.01e5, (name, f[name], r[name])
        assert abs(f["t_settle"] - r["t_settle"]) < 1e-3 + 1e-9, (f["t_settle"], r["t_settle"])
    assert abs(fast[0]["y_mean"] - ref[0]["y_mean"]) < 1e-9
    assert fast[0]["y_crossings"] == ref[0]["y_crossings"]
