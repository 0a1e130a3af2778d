"""target/fmu/circuit.ssp: the valve and the pump as an SSP 1.0 system (fmu-packaging/src/ssp.rs).

The package is checked against the SSP 1.0 schemas fmpy ships, against both FMUs' model
descriptions (connections, units, the set pressure p_set of each parameter set), and by running it: libcosim
(archive, unpacked folder, each variant) and fmpy's simulate_ssp (with the workarounds of
ssp_fmpy.py) against the monolithic reference `circuit --av 0` (the SSP's default experiment
has the DCV closed: the valve's av start value), within the coupling bound of
test_cosim_circuit.py for the SSP's own step h: |dP| <= 2 h max|dP/dt|, |dQ| <= 2 h max|dQ/dt|
over the reference run; and each setting in libcosim against the Rust Jacobi of the same
exchange (`circuit --av 0 --jacobi h`). The references take the pilot precompression yo the FMU
solves from each set's p_set (read back from it), so that they run the valve the SSP runs.

The step is the one packaging derives (docs/PUMP.md section 6): with the DCV closed the valve
is shut until its pilot cracks (tens of ms into the run, the later the higher p_set), its
hose-valve mode is damped only by the hose (measured -5.4 +- 987i rad/s), and the exchange's
loop lag takes about omega^2 h / 2 from it; at the circuit tests' h = 1e-4 s (49 1/s) the
exchange grows the mode and the 315 bar run leaves the bound (1.01 of it, Rust Jacobi).
"""

from __future__ import annotations

import math
import zipfile
from pathlib import Path

import numpy as np
import pytest

import ssp_fmpy
import util
from test_cosim_circuit import H, compare, run_circuit

ROOT = Path(__file__).resolve().parents[2]
SSP = ROOT / "target" / "fmu" / "circuit.ssp"
SETTINGS = util.SETTINGS_BAR  # the data sheet's set pressures [bar], one parameter set each


@pytest.fixture(scope="module")
def ssp():
    if not SSP.is_file():
        pytest.fail(f"{SSP} is missing: cargo run --release -p fmu-packaging", pytrace=False)
    return SSP


@pytest.fixture(scope="module")
def unpacked(ssp, tmp_path_factory):
    d = tmp_path_factory.mktemp("circuit_ssp")
    with zipfile.ZipFile(ssp) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="module")
def mds(unpacked):
    from fmpy import read_model_description

    return {n: read_model_description(str(unpacked / "resources" / f"{f}.fmu"))
            for n, f in [("valve", "pilot_valve"), ("pump", "pump_circuit")]}


def validate(xml_bytes, xsd):
    import fmpy.ssp
    from lxml import etree

    schema = etree.XMLSchema(file=str(Path(fmpy.ssp.__file__).parent / "schema" / xsd))
    doc = etree.fromstring(xml_bytes)
    assert schema.validate(doc), schema.error_log
    return doc


def ssv_p_set(ssp, setting):
    """The one parameter of the set valve_<setting>bar.ssv: p_set [Pa] (its unit checked)."""
    with zipfile.ZipFile(ssp) as z:
        doc = validate(z.read(f"resources/valve_{setting}bar.ssv"), "SystemStructureParameterValues.xsd")
    (p,) = doc.findall("ssv:Parameters/ssv:Parameter", ssp_fmpy.NS)
    assert p.get("name") == "p_set"
    real = p.find("ssv:Real", ssp_fmpy.NS)
    assert real.get("unit") == "Pa"
    return float(real.get("value"))


@pytest.fixture(scope="module")
def set_yo(ssp, unzipdir, md):
    """{setting: the yo [m] the valve FMU solves from that set's p_set} (None: the defaults)."""
    out = {s: util.solved_yo(unzipdir, md, p_set=ssv_p_set(ssp, s)) for s in SETTINGS}
    out[None] = util.solved_yo(unzipdir, md)
    return out


def test_archive_layout_and_schemas(ssp):
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
        ssds = {n: z.read(n) for n in names if n.endswith(".ssd")}
        assert z.read("resources/pilot_valve.fmu") == (ROOT / "target/fmu/pilot_valve.fmu").read_bytes()
        assert z.read("resources/pump_circuit.fmu") == (ROOT / "target/fmu/pump_circuit.fmu").read_bytes()
    assert set(ssds) == {"SystemStructure.ssd", *(f"valve_{s}bar.ssd" for s in SETTINGS)}
    assert {f"resources/valve_{s}bar.ssv" for s in SETTINGS} <= names
    assert all("/" not in n or n.startswith("resources/") for n in names), names
    roots = {n: validate(x, "SystemStructureDescription.xsd") for n, x in ssds.items()}
    # variants carry distinct names (SSP 1.0 section 3)
    assert len({r.get("name") for r in roots.values()}) == len(roots)
    from fmpy.ssp.ssd import read_ssd

    read_ssd(str(ssp))  # fmpy's own reader (validates too)


def test_connections_units_and_experiment(ssp, mds):
    root = ssp_fmpy.read_ssd_xml(ssp)
    sys_ = root.find("ssd:System", ssp_fmpy.NS)
    conns = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in sys_.findall("ssd:Connections/ssd:Connection", ssp_fmpy.NS)}
    assert conns == {("pump", "Q", "valve", "Qp"), ("valve", "P", "pump", "P")}
    ssp_fmpy.check_connected(root)
    units = {u.get("name"): {k: int(v) for k, v in u.find("ssc:BaseUnit", ssp_fmpy.NS).attrib.items()}
             for u in root.findall("ssd:Units/ssc:Unit", ssp_fmpy.NS)}
    assert units["Pa"] == {"kg": 1, "m": -1, "s": -2} and units["m3/s"] == {"m": 3, "s": -1}
    for comp in sys_.findall("ssd:Elements/ssd:Component", ssp_fmpy.NS):
        md = mds[comp.get("name")]
        var = {v.name: v for v in md.modelVariables}
        assert comp.get("source") == f"resources/{md.coSimulation.modelIdentifier}.fmu"
        for con in comp.findall("ssd:Connectors/ssd:Connector", ssp_fmpy.NS):
            v = var[con.get("name")]
            assert con.get("kind") == v.causality
            assert con.find("ssc:Real", ssp_fmpy.NS).get("unit") == v.unit
            assert v.unit in units
    stop, h = ssp_fmpy.default_experiment(root)
    assert stop == float(mds["valve"].defaultExperiment.stopTime)
    # the coupling step of docs/PUMP.md section 6 from both FMUs' start values: the hose-valve
    # mode resolved (omega h <= 0.2) and the loop lag within the hose's damping, the largest
    # 1-2-5 step that meets both
    st = {n: {v.name: float(v.start) for v in md.modelVariables if v.type == "Real" and v.start}
          for n, md in mds.items()}
    pu, va = st["pump"], st["valve"]
    omega = math.sqrt((pu["Bh"] / pu["Vh"] + va["B"] / va["V"]) / pu["Lh"])
    sigma = pu["Rh"] / (2 * pu["Lh"])
    assert omega * h <= 0.2 and omega**2 * h / 2 <= sigma, (omega, sigma, h)
    limit = min(0.2 / omega, 2 * sigma / omega**2)
    assert h > 0.4 * limit and f"{h:.0e}"[0] in "125", (h, limit)
    # the reference grid is a whole number of coupling steps
    assert abs(H / h - round(H / h)) < 1e-9


@pytest.mark.parametrize("setting", SETTINGS)
def test_each_parameter_set_is_a_set_pressure(ssp, mds, set_yo, setting):
    """valve_<S>bar.ssv sets p_set = S bar exactly, in the unit of the valve's p_set (Pa), within
    its range; the FMU solves a precompression from it inside yo's range, the larger the higher
    the set pressure; the variant binds it."""
    var = {v.name: v for v in mds["valve"].modelVariables}
    assert var["p_set"].unit == "Pa" and var["p_set"].causality == "parameter"
    p_set = ssv_p_set(ssp, setting)
    assert p_set == setting * 1e5
    assert 0 < p_set <= float(var["p_set"].max)
    yo = set_yo[setting]
    assert 0 < yo < float(var["yo"].max), yo
    higher = [s for s in SETTINGS if s > setting]
    assert all(set_yo[s] > yo for s in higher), set_yo
    root = ssp_fmpy.read_ssd_xml(ssp, f"valve_{setting}bar.ssd")
    (b,) = root.findall("ssd:System/ssd:Elements/ssd:Component/ssd:ParameterBindings/ssd:ParameterBinding",
                        ssp_fmpy.NS)
    assert b.get("source") == f"resources/valve_{setting}bar.ssv"


def test_parameter_set_descriptions_read_as_prose(ssp):
    """Each set's description (what a user sees of it in an SSP tool) names its set pressure and
    Q_set, and is one line of prose: no line break, no run of blanks (a source line continued
    inside a string literal leaves its indentation in the text)."""
    with zipfile.ZipFile(ssp) as z:
        for s in SETTINGS:
            d = validate(z.read(f"resources/valve_{s}bar.ssv"), "SystemStructureParameterValues.xsd").get("description")
            assert f"{s} bar" in d and "Q_set" in d, d
            assert "  " not in d and "\n" not in d, repr(d)


def run_libcosim(path, t_end, h, every=1):
    """Steps the execution built from `path` (.ssp, folder or .ssd) with its own algorithm and
    step h; P of the valve and Q of the pump after every `every` steps."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(path))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {s: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for s, i in idx.items()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = int(round(t_end / (h * every)))
    out = np.full(n + 1, np.nan, dtype=[("time", float), ("P", float), ("Q", float)])
    out["time"] = np.arange(n + 1) * h * every
    for k in range(n):
        for _ in range(every):
            assert ex.step(), f"libcosim step at {k * every * h} s failed: {ex.status()}"
        out["P"][k + 1] = obs.last_real_values(idx["valve"], [vr["valve"]["P"]])[0]
        out["Q"][k + 1] = obs.last_real_values(idx["pump"], [vr["pump"]["Q"]])[0]
    return out


@pytest.fixture(scope="module")
def step(ssp):
    """The SSP's coupling step h and the steps per point of the reference grid (H)."""
    _, h = ssp_fmpy.default_experiment(ssp_fmpy.read_ssd_xml(ssp))
    return h, int(round(H / h))


@pytest.fixture(scope="module")
def refs(ssp, set_yo, tmp_path_factory):
    """The monolithic reference with the DCV closed, at the valve's defaults and each setting
    (the yo the FMU solves from its p_set)."""
    tmp = tmp_path_factory.mktemp("circuit_ref")
    out = {None: run_circuit(tmp, "--av", "0", "--set", f"yo={set_yo[None]!r}")}
    for s in SETTINGS:
        out[s] = run_circuit(tmp, "--av", "0", "--set", f"yo={set_yo[s]!r}")
    return out


@pytest.fixture(scope="module")
def jacobis(ssp, step, set_yo, tmp_path_factory):
    """The same exchange as libcosim's (Jacobi at the SSP's step) without FMI or libcosim: the
    Rust co-simulation of the circuit binary, at each setting, on the reference grid."""
    h, every = step
    tmp = tmp_path_factory.mktemp("circuit_jacobi")
    return {s: run_circuit(tmp, "--av", "0", "--jacobi", repr(h), "--set", f"yo={set_yo[s]!r}")[::every]
            for s in SETTINGS}


def within_bound(ref, co, h, setting=None):
    """co on the reference grid within the coupling bound for step h; the ratios to it. For P
    the bound adds the friction band at the pump's ~29 L/min (the data sheet's rising minus
    falling steady state): the exchange's error moves the main piston's path, and its Coulomb
    friction then holds it at another point of the band than the monolithic run's."""
    n = len(co)
    eP, eQ, bP, bQ = compare(ref[:n], co, skip_first=True, h=h)
    bP += util.friction_band((setting or 100) * util.BAR, 29.0)
    assert eP < bP and eQ < bQ, (eP / bP, eQ / bQ)
    return eP / bP, eQ / bQ


def test_libcosim_runs_the_archive_and_the_folder_to_the_reference(ssp, unpacked, refs, step):
    pytest.importorskip("libcosimpy")
    stop, h = ssp_fmpy.default_experiment(ssp_fmpy.read_ssd_xml(ssp))
    a = run_libcosim(ssp, stop, h, step[1])
    f = run_libcosim(unpacked, stop, h, step[1])
    assert np.array_equal(a["P"][1:], f["P"][1:])
    within_bound(refs[None], a, h, None)


@pytest.mark.parametrize("setting", SETTINGS)
def test_libcosim_runs_each_setting_to_the_reference(ssp, unpacked, refs, jacobis, step, setting):
    """The variant valve_<S>bar.ssd (its binding applied by libcosim) within the coupling bound
    of the monolithic reference over the whole run, and against the Rust Jacobi of the same
    exchange, P and Q within 1e-6 of their largest values (the tolerance of
    test_cosim_circuit.py's fmpy master against it: the integrators', rtol 1e-6); the settled
    pressure lies above the set pressure (the rising curve from Q_set = 1 L/min to the ~28-29
    L/min the pump delivers) and within 25 % of it."""
    pytest.importorskip("libcosimpy")
    stop, h = ssp_fmpy.default_experiment(ssp_fmpy.read_ssd_xml(ssp))
    co = run_libcosim(unpacked / f"valve_{setting}bar.ssd", stop, h, step[1])
    n = len(co)
    jac = jacobis[setting][:n]
    assert np.allclose(co["time"][1:], jac["t"][1:], atol=1e-9)
    dP = np.abs(co["P"][1:] - jac["P"][1:])
    dQ = np.abs(co["Q"][1:] - jac["Q"][1:])
    p_end = co["P"][-1]
    print(f"{setting} bar: against the Rust Jacobi max |dP| = {dP.max():.3g} Pa, max |dQ| = {dQ.max():.3g} "
          f"m3/s; P(0.5 s) = {p_end / 1e5:.4f} bar")
    assert dP.max() < 1e-6 * np.max(np.abs(jac["P"])), dP.max()
    assert dQ.max() < 1e-6 * np.max(np.abs(jac["Q"])), dQ.max()
    rP, rQ = within_bound(refs[setting], co, h, setting)
    print(f"{setting} bar: against the reference max |dP| = {rP:.2f} of the bound, max |dQ| = {rQ:.2f}")
    assert setting * 1e5 < p_end < 1.25 * setting * 1e5


@pytest.mark.parametrize("variant", [None, 200, 315])
def test_fmpy_simulate_ssp_runs_it_to_the_reference(ssp, refs, step, variant):
    name = "SystemStructure.ssd" if variant is None else f"valve_{variant}bar.ssd"
    h, every = step
    r = ssp_fmpy.simulate(ssp, name)[::every]
    co = np.zeros(len(r), dtype=[("time", float), ("P", float), ("Q", float)])
    co["time"], co["P"], co["Q"] = r["time"], r["valve.P"], r["pump.Q"]
    within_bound(refs[variant], co, h, variant)


def rewrite_ssd(ssp, tmp_path, edit, name="SystemStructure.ssd"):
    """A copy of the SSP whose SystemStructure.ssd is `edit(text of name)`."""
    out = tmp_path / "edited.ssp"
    with zipfile.ZipFile(ssp) as z, zipfile.ZipFile(out, "w") as w:
        text = z.read(name).decode()
        for item in z.infolist():
            data = edit(text).encode() if item.filename == "SystemStructure.ssd" else z.read(item)
            w.writestr(item, data)
    return out


def test_fmpy_bugs_the_helper_works_around(ssp, tmp_path):
    """Without the workarounds fmpy gets it wrong: (1) an unconnected input connector (here an
    added `av` of the valve) is wired to the source of the connection before it, the pump's Q
    (a run then feeds the flow to the DCV area and fails when it turns negative); the helper
    refuses such an SSD. (2) The 200 bar variant's binding is not applied by simulate_ssp
    alone (the default pressure is reached); the helper applies it."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import get_connections, read_ssd

    extra = '<ssd:Connector name="av" kind="input"><ssc:Real unit="m2"/></ssd:Connector>\n          '
    marker = '<ssd:Connector name="P" kind="output" description="Inlet'
    bad = rewrite_ssd(ssp, tmp_path, lambda t: t.replace(marker, extra + marker))
    wiring = {(f"{a.parent.name}.{a.name}", f"{b.parent.name}.{b.name}")
              for a, b in get_connections(read_ssd(str(bad)).system)}
    assert ("pump.Q", "valve.av") in wiring, wiring
    with pytest.raises(ValueError, match="valve.av"):
        ssp_fmpy.simulate(bad)

    stop, h = ssp_fmpy.default_experiment(ssp_fmpy.read_ssd_xml(ssp))
    variant = rewrite_ssd(ssp, tmp_path, lambda t: t, name="valve_200bar.ssd")
    plain = simulate_ssp(str(variant), stop_time=stop, step_size=h)
    helped = ssp_fmpy.simulate(variant)
    default = ssp_fmpy.simulate(ssp)
    print(f"200 bar variant: P end {plain['valve.P'][-1] / 1e5:.2f} bar (fmpy alone), "
          f"{helped['valve.P'][-1] / 1e5:.2f} bar (bindings applied)")
    assert abs(plain["valve.P"][-1] - default["valve.P"][-1]) < 1e3
    assert helped["valve.P"][-1] > 200e5


def every_parameter_ssv(md, name="valve_every_parameter"):
    """A parameter set that writes every parameter of the valve (each variable of causality
    "parameter", Real and Boolean) with its start value, as an SSP tool exporting a component's
    whole parameterisation does. yo is a calculated parameter: not among them."""
    rows = []
    for v in md.modelVariables:
        if v.causality != "parameter":
            continue
        assert v.type in ("Real", "Boolean"), (v.name, v.type)
        assert v.start is not None, v.name
        rows.append(f'    <ssv:Parameter name="{v.name}"><ssv:{v.type} value="{v.start}"/></ssv:Parameter>')
    assert "yo" not in {v.name for v in md.modelVariables if v.causality == "parameter"}
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="{name}"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon">
  <ssv:Parameters>
{chr(10).join(rows)}
  </ssv:Parameters>
</ssv:ParameterSet>
""", len(rows)


@pytest.fixture(scope="module")
def every_parameter_ssp(ssp, mds, tmp_path_factory):
    """circuit.ssp with SystemStructure.ssd's valve bound to the every-parameter set (the
    100 bar variant's system, its binding pointed at resources/valve_every_parameter.ssv)."""
    text, n = every_parameter_ssv(mds["valve"])
    validate(text.encode(), "SystemStructureParameterValues.xsd")
    out = tmp_path_factory.mktemp("every_parameter") / "every_parameter.ssp"
    with zipfile.ZipFile(ssp) as z, zipfile.ZipFile(out, "w") as w:
        ssd = z.read("valve_100bar.ssd").decode()
        binding = 'source="resources/valve_100bar.ssv"'
        assert ssd.count(binding) == 1
        ssd = ssd.replace(binding, 'source="resources/valve_every_parameter.ssv"')
        for item in z.infolist():
            data = ssd.encode() if item.filename == "SystemStructure.ssd" else z.read(item)
            w.writestr(item, data)
        w.writestr("resources/valve_every_parameter.ssv", text)
    return out, n


T_EVERY = 0.1  # [s]: the DCV closed from rest, past the pilot's cracking


def test_a_set_of_every_parameter_initialises_and_changes_nothing_in_libcosim(ssp, every_parameter_ssp, step):
    """libcosim applies the binding that writes all of the valve's parameters (every one at its
    start value, p_set, Q_set, yo_screw and set_by_screw among them) before
    initialisation: the system initialises without an error and runs as the package's own
    SystemStructure.ssd (no binding), bit for bit."""
    pytest.importorskip("libcosimpy")
    path, n = every_parameter_ssp
    print(f"{n} parameters written")
    _, h = ssp_fmpy.default_experiment(ssp_fmpy.read_ssd_xml(ssp))
    got = run_libcosim(path, T_EVERY, h, step[1])
    ref = run_libcosim(ssp, T_EVERY, h, step[1])
    print(f"P({T_EVERY} s) = {got['P'][-1] / 1e5:.4f} bar (package's {ref['P'][-1] / 1e5:.4f} bar)")
    assert np.all(np.isfinite(got["P"][1:]))
    assert np.array_equal(got["P"][1:], ref["P"][1:]) and np.array_equal(got["Q"][1:], ref["Q"][1:])


def test_a_set_of_every_parameter_initialises_and_changes_nothing_in_fmpy(ssp, every_parameter_ssp):
    """The same through fmpy's simulate_ssp (bindings applied by ssp_fmpy, Boolean literals
    converted): initialises, and runs as the package's SystemStructure.ssd, bit for bit."""
    path, _ = every_parameter_ssp
    got = ssp_fmpy.simulate(path, stop_time=T_EVERY)
    ref = ssp_fmpy.simulate(ssp, stop_time=T_EVERY)
    assert len(ssp_fmpy.bindings(path, ssp_fmpy.read_ssd_xml(path)).parameters) == every_parameter_ssp[1]
    assert np.all(np.isfinite(got["valve.P"][1:]))
    assert np.array_equal(got["valve.P"][1:], ref["valve.P"][1:])
    assert np.array_equal(got["pump.Q"][1:], ref["pump.Q"][1:])
