"""tools/design_study.py on a small sweep through a dask LocalCluster.

Six S1 runs: yo for the settings 50, 100, 200 and 315 bar (yo = S aP0 / ky; the cracking pressure
must rise with yo), one with a rejected parameter (cy < 0: fmi2Error, the row keeps the FMU's
message), one at the defaults (yo = 2.7318 mm, the 100 bar setting; cy = 21 N s/m).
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
    plan = [{"yo": util.yo_for(s * util.BAR), "cy": util.CY} for s in SETTINGS]
    plan.append({"yo": util.YO, "cy": -5.0})  # invalid: cy must be >= 0
    plan.append({"yo": util.YO, "cy": util.CY})
    rows = design_study.sweep(plan, fmu=fmu_path, n_workers=2, progress=False)
    return plan, rows


def test_every_run_is_a_row_in_plan_order(sweep):
    plan, rows = sweep
    assert len(rows) == len(plan)
    for i, (p, r) in enumerate(zip(plan, rows)):
        assert r["run"] == i
        assert r["yo"] == p["yo"] and r["cy"] == p["cy"]


def test_the_invalid_parameter_is_an_error_row_with_the_message(sweep):
    _, rows = sweep
    bad = rows[4]
    assert bad["status"] == "error"
    assert "cy" in bad["error"] and "fmi2SetReal" in bad["error"], bad["error"]
    assert all(np.isnan(bad[f]) for f in ("p_crack", "p_rated", "overshoot"))
    assert [r["status"] for i, r in enumerate(rows) if i != 4] == ["ok"] * 5


def test_cracking_pressure_rises_with_yo(sweep):
    """The pilot spring sets the pressure: each step of the setting shows as more than 40 % of
    itself in the cracking pressure, and its slope over yo lies within 30 % of ky / aP0 =
    36.6 bar/mm. Not closer: S1 reads the cracking point on the 1 ms grid while P rises fast (up
    to B Qp / V = 70 bar/ms once the DCV is shut), so it lies above the static pilot balance, the
    more the higher the setting (measured 3 bar at 50 bar, 21 bar at 315 bar)."""
    plan, rows = sweep
    pc = [rows[i]["p_crack"] for i in range(4)]
    yo = [plan[i]["yo"] for i in range(4)]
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


def test_defaults_match_the_model_md_figures(sweep):
    """The defaults' row: relieving at docs/model.md section 9's 109.26 bar (0.5 %), above the
    cracking pressure, a pilot that settles (no chatter), 2 % settled within 50 ms."""
    _, rows = sweep
    r = rows[5]
    # util.S1_P_SS is a regression pin (the model's own S1 figure; docs/CLAIMS.md)
    assert abs(r["p_rated"] - util.S1_P_SS) < 0.005 * util.S1_P_SS, r["p_rated"]
    assert r["p_rated"] > r["p_crack"] and r["override"] == pytest.approx(r["p_rated"] - r["p_crack"])
    assert r["chatter"] is False or r["chatter"] == False  # noqa: E712
    assert 0.0 < r["t_settle"] < 0.05


def test_table_and_plots_are_written(sweep, tmp_path):
    _, rows = sweep
    written = design_study.write_table(rows, ["yo", "cy"], tmp_path)
    with open(tmp_path / "design_study.csv") as fh:
        table = list(csv.DictReader(fh))
    assert len(table) == len(rows)
    assert table[4]["status"] == "error" and "cy" in table[4]["error"]
    pngs = design_study.plot_figures(rows, ["yo", "cy"], tmp_path)
    assert all(p.is_file() and p.stat().st_size > 0 for p in [*written, *pngs])


def test_plans():
    assert design_study.parse_grid("yo=1e-3:4e-3:4") == ("yo", pytest.approx([1e-3, 2e-3, 3e-3, 4e-3]))
    assert design_study.parse_grid("V2=1e-6,2e-6") == ("V2", [1e-6, 2e-6])
    assert len(design_study.grid_plan([("a", [1, 2]), ("b", [3, 4, 5])])) == 6
    a = design_study.lhs_plan(50, [("d1", 0.6e-3, 1.4e-3), ("yo", 1e-3, 3e-3)], seed=3)
    b = design_study.lhs_plan(50, [("d1", 0.6e-3, 1.4e-3), ("yo", 1e-3, 3e-3)], seed=3)
    assert a == b  # seeded
    for name, lo, hi in [("d1", 0.6e-3, 1.4e-3), ("yo", 1e-3, 3e-3)]:
        u = (np.array([p[name] for p in a]) - lo) / (hi - lo)
        # one sample in each of the 50 strata
        assert sorted(np.floor(u * 50).astype(int)) == list(range(50))


@pytest.fixture(scope="module")
def engines(fmu_path):
    """The same plan through both engines: the defaults (the 100 bar yo), two designs moved out
    of the defaults' windows of docs/defaults.md so that the pilot chatters (the added pilot
    damping cy below its window, 10 N s/m, where the pilot mode is unstable; the orifice pair
    with d1 above its window and a narrow d2, 1.1 and 0.8 mm, which leaves the pilot mode poorly
    damped), a rejected parameter."""
    plan = [{"yo": util.YO}, {"cy": 10.0}, {"d1": 1.1e-3, "d2": 0.8e-3}, {"cy": -5.0}]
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
    assert [r["status"] for r in fast] == [r["status"] for r in ref] == ["ok", "ok", "ok", "error"]
    assert "cy" in fast[3]["error"] and "fmi2SetReal" in fast[3]["error"], fast[3]["error"]
    assert [r["chatter"] for r in fast[:3]] == [r["chatter"] for r in ref[:3]] == [False, True, True]
    for f, r in zip(fast[:3], ref[:3]):
        print(", ".join(f"{n} {f[n] / 1e5:.4f} / {r[n] / 1e5:.4f} bar" for n in ("p_crack", "p_rated", "p_peak"))
              + f"; y_std {f['y_std'] * 1e6:.3f} / {r['y_std'] * 1e6:.3f} um (fast / fmpy)")
        for name in ("p_crack", "p_rated", "p_peak", "override"):
            assert abs(f[name] - r[name]) < 0.01e5, (name, f[name], r[name])
        assert abs(f["t_settle"] - r["t_settle"]) < 1e-3 + 1e-9, (f["t_settle"], r["t_settle"])
    assert abs(fast[0]["y_mean"] - ref[0]["y_mean"]) < 1e-9
    assert fast[0]["y_crossings"] == ref[0]["y_crossings"]
