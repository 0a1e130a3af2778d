#!/usr/bin/env python3
"""The valve fitted to a catalogue curve, checked through the FMU with fmpy.

`scenarios calibrate --curve FILE.csv --out DIR` writes DIR/fit.json and DIR/fit.ssv (one
fit_<setting>bar.ssv per setting where the curve has several). This example

1. reads the fitted parameters, from fit.ssv (an SSP 1.0 parameter set, validated against its
   schema by fmpy) or from fit.json's "parameters" (the same values), and sets them as start
   values of pilot_valve.fmu;
2. runs the data sheet's slow test: DCV closed, tank at 0 bar, the pump flow ramped
   5 -> 120 -> 5 L/min with each direction lasting T seconds, starting at the steady state at
   5 L/min, and reads the inlet pressure where the flow passes each catalogue point (rising
   points on the way up, falling points on the way down);
3. optionally (--circuit) runs target/fmu/circuit.ssp, the pump and hose feeding the valve, with
   the fitted valve's parameters, and compares where the circuit relieves with the fitted curve.

    python examples/calibrate_fmpy.py DIR [--fmu target/fmu/pilot_valve.fmu] [--json] [--T 20]
                                          [--circuit [--ssp target/fmu/circuit.ssp]]

Units: the FMU's SI (Pa, m3/s); printed in bar and L/min.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
VALVE_FMU = ROOT / "target" / "fmu" / "pilot_valve.fmu"
CIRCUIT_SSP = ROOT / "target" / "fmu" / "circuit.ssp"
BAR = 1e5
LPM = 1e-3 / 60.0
Q_LO, Q_HI = 5 * LPM, 120 * LPM  # the ramp's ends [m3/s]


def parameters_from_ssv(path):
    """name -> value (SI) of an SSP parameter set (read and schema-checked by fmpy)."""
    from fmpy.ssp.ssd import read_ssv

    return {p.name: float(p.value) for p in read_ssv(str(path)).parameters}


def load_fit(fit_dir, use_json=False, setting=0):
    """(parameters of `setting`, fit.json as a dict): from the setting's .ssv file, or from
    fit.json's parameters (first setting) with use_json."""
    fit_dir = Path(fit_dir)
    fit = json.loads((fit_dir / "fit.json").read_text())
    if use_json:
        if setting != 0:
            raise ValueError("fit.json's parameters are those of the first setting: use the .ssv files")
        return dict(fit["parameters"]), fit
    return parameters_from_ssv(fit_dir / fit["settings"][setting]["ssv"]), fit


def ramp_times(Q, branch, T):
    """When the ramp 5 -> 120 -> 5 L/min (each direction T s) passes the flow Q [m3/s]."""
    f = (Q - Q_LO) / (Q_HI - Q_LO)
    return f * T if branch == "rising" else T + (1.0 - f) * T


def slow_ramp(params, points, T=20.0, fmu=VALVE_FMU, dt=None):
    """P [Pa] read where the slow ramp passes each point (dicts with Q_lpm and branch), and the
    trajectory (time [s], P [Pa]). The run starts at the steady state at 5 L/min."""
    from fmpy import simulate_fmu

    dt = T / 4000.0 if dt is None else dt
    signal = np.array(
        [(0.0, 0.0, Q_LO, 0.0), (T, 0.0, Q_HI, 0.0), (2 * T, 0.0, Q_LO, 0.0)],
        dtype=[("time", np.float64), ("av", np.float64), ("Qp", np.float64), ("Pt", np.float64)],
    )
    start = dict(params)
    start.update(steady_init=True, av=0.0, Pt=0.0, Qp=Q_LO)
    res = simulate_fmu(
        str(fmu),
        start_time=0.0,
        stop_time=2 * T,
        output_interval=dt,
        start_values=start,
        input=signal,
        output=["P"],
        fmi_type="CoSimulation",
    )
    t, P = res["time"], res["P"]
    readings = []
    for pt in points:
        q = pt["Q_lpm"] * LPM
        if not Q_LO <= q <= Q_HI:
            raise ValueError(f"the point at {pt['Q_lpm']} L/min is outside the ramp's 5-120 L/min")
        readings.append(float(np.interp(ramp_times(q, pt["branch"], T), t, P)))
    return readings, (t, P)


def circuit(params, ssp=CIRCUIT_SSP, stop_time=None):
    """circuit.ssp (pump and hose -> valve, DCV closed) run by fmpy with the valve's parameters
    set to `params`: (pump flow Q [m3/s], valve P [Pa]) at the end of the run."""
    from fmpy.ssp.ssd import Parameter, ParameterSet
    from fmpy.ssp.simulation import simulate_ssp

    # fmpy 0.3.32 applies only the parameter_set argument, with names qualified by component.
    ps = ParameterSet(name="fit")
    for name, value in params.items():
        p = Parameter(name=f"valve.{name}")
        p.type, p.value = "Real", str(value)
        ps.parameters.append(p)
    stop, h = default_experiment(ssp)
    res = simulate_ssp(str(ssp), stop_time=stop if stop_time is None else stop_time, step_size=h, parameter_set=ps)
    return float(res["pump.Q"][-1]), float(res["valve.P"][-1])


def default_experiment(ssp):
    """(stop time [s], coupling step [s]) of the SSP's SystemStructure.ssd: its
    DefaultExperiment and the OSP fixed-step annotation the packaging writes."""
    import zipfile
    from xml.etree import ElementTree

    ns = {
        "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
        "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
        "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
    }
    with zipfile.ZipFile(ssp) as z:
        root = ElementTree.fromstring(z.read("SystemStructure.ssd"))
    de = root.find("ssd:DefaultExperiment", ns)
    algo = de.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", ns)
    return float(de.get("stopTime")), float(algo.get("baseStepSize"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fit_dir", help="the --out DIR of scenarios calibrate")
    ap.add_argument("--fmu", default=str(VALVE_FMU))
    ap.add_argument("--json", action="store_true", help="take fit.json's parameters instead of fit.ssv")
    ap.add_argument("--T", type=float, default=20.0, help="duration of each ramp direction [s]")
    ap.add_argument("--circuit", action="store_true", help="also run circuit.ssp with the fitted valve")
    ap.add_argument("--ssp", default=str(CIRCUIT_SSP))
    a = ap.parse_args(argv)
    fit = json.loads((Path(a.fit_dir) / "fit.json").read_text())
    worst = 0.0
    print(f"{'setting bar':>11} {'Q L/min':>8} {'branch':>8} {'catalogue bar':>13} {'FMU bar':>9} {'FMU - cat. bar':>14}")
    for k, s in enumerate(fit["settings"]):
        params, _ = load_fit(a.fit_dir, a.json and k == 0, k)
        pts = [p for p in fit["points"] if p["setting"] == k]
        got, _ = slow_ramp(params, pts, T=a.T, fmu=a.fmu)
        for p, P in zip(pts, got):
            d = P / BAR - p["p_bar"]
            worst = max(worst, abs(d))
            print(f"{s['p_set_bar']:11.2f} {p['Q_lpm']:8.2f} {p['branch']:>8} {p['p_bar']:13.3f} {P / BAR:9.3f} {d:+14.3f}")
    print(f"largest |FMU - catalogue| {worst:.3f} bar (ramp 5 -> 120 -> 5 L/min, {a.T:g} s each way)")
    if a.circuit:
        params, _ = load_fit(a.fit_dir, a.json)
        Q, P = circuit(params, a.ssp)
        curve = fit["datasheet"]["settings"][0]["curve"]
        qs = [c["Q_lpm"] for c in curve]
        ps = [c["rising_bar"] for c in curve]
        print(
            f"circuit.ssp with the fitted valve: the pump delivers {Q / LPM:.2f} L/min at {P / BAR:.2f} bar; "
            f"the fitted static curve gives {np.interp(Q / LPM, qs, ps):.2f} bar (rising) at that flow"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
