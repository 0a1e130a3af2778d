"""Running target/fmu/circuit.ssp with fmpy 0.3.32's fmpy.ssp.simulate_ssp, around its bugs.

fmpy 0.3.32 (fmpy/ssp/simulation.py, fmpy/ssp/ssd.py) has three bugs that matter here, and labels
its results one step early:

1. An input connector with no connection is wired to the source of the connection found for
   the connector before it (get_connections keeps the previous start_p when no connection
   matches). circuit.ssp declares only connected input connectors; `check_connected` refuses
   an SSD that does not, rather than let the run go wrong silently.
2. ParameterBindings are parsed (read_ssd reads the .ssv files) but never applied: only the
   `parameter_set` argument of simulate_ssp reaches the FMUs, with names qualified by the
   component (`valve.p_set`). `bindings` collects the bindings of SystemStructure.ssd or of a
   variant .ssd (fmpy reads only SystemStructure.ssd; the variants of circuit.ssp differ from
   it in their bindings alone) and qualifies the names.
3. A Boolean parameter value is applied as `value != 0.0` of the SSV's text, so "false" sets
   true (set_value, "TODO: convert literals"); `bindings` turns the literals into 1.0 and 0.0.
4. A row of the result holds the outputs after the step from `time` to `time + h` under the
   label `time`; `simulate` relabels it `time + h` and adds the start row (the FMUs' outputs
   at t0 are not recorded by fmpy; the columns are NaN there).
"""

from __future__ import annotations

import zipfile

import numpy as np

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}


def read_ssd_xml(ssp, ssd_name="SystemStructure.ssd"):
    from lxml import etree

    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read(ssd_name))


def check_connected(root):
    """Raises ValueError if a component's input connector has no connection (bug 1)."""
    system = root.find("ssd:System", NS)
    ends = {(c.get("endElement"), c.get("endConnector"))
            for c in system.findall("ssd:Connections/ssd:Connection", NS)}
    starts = {(c.get("startElement"), c.get("startConnector"))
              for c in system.findall("ssd:Connections/ssd:Connection", NS)}
    for comp in system.findall("ssd:Elements/ssd:Component", NS):
        for con in comp.findall("ssd:Connectors/ssd:Connector", NS):
            key = (comp.get("name"), con.get("name"))
            if con.get("kind") == "input" and key not in ends and key not in starts:
                raise ValueError(f"input connector {'.'.join(key)} has no connection: fmpy 0.3.32 "
                                 "would wire it to the previous connection's source")


def bindings(ssp, root):
    """The ParameterBindings of every component of the SSD `root` as one fmpy ParameterSet
    with names `component.variable` (bug 2); later bindings override earlier ones."""
    from fmpy.ssp.ssd import ParameterSet, _get_parameter_set, read_ssv

    values = {}
    for comp in root.findall("ssd:System/ssd:Elements/ssd:Component", NS):
        for b in comp.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            sets = []
            if b.get("source"):
                sets.append(read_ssv(ssp, resource=b.get("source")))
            sets += [_get_parameter_set(s) for s in b.findall("ssd:ParameterValues/ssv:ParameterSet", NS)]
            prefix = b.get("prefix", "")
            for s in sets:
                for p in s.parameters:
                    name = f"{comp.get('name')}.{prefix}{p.name}"
                    p.name = name
                    if p.type == "Boolean":  # bug 3
                        literal = str(p.value).strip().lower()
                        if literal not in ("true", "false", "1", "0"):
                            raise ValueError(f"{name}: Boolean value {p.value!r}")
                        p.value = 1.0 if literal in ("true", "1") else 0.0
                    values[name] = p
    return ParameterSet(name="bindings", parameters=list(values.values()))


def default_experiment(root):
    """(stop time, step) of the SSD: the DefaultExperiment and its OSP fixed-step annotation."""
    de = root.find("ssd:DefaultExperiment", NS)
    stop = float(de.get("stopTime"))
    algo = de.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    return stop, float(algo.get("baseStepSize"))


def simulate(ssp, ssd_name="SystemStructure.ssd", stop_time=None, step_size=None):
    """simulate_ssp of `ssp` with the bindings of `ssd_name` applied; a structured array with
    `time` at the end of each step (row 0: t = 0, NaN), k h for k = 0..stop/h, and one column
    per connector, `component.connector`."""
    from fmpy.ssp.simulation import simulate_ssp

    root = read_ssd_xml(ssp, ssd_name)
    check_connected(read_ssd_xml(ssp))  # fmpy runs SystemStructure.ssd's structure
    check_connected(root)
    stop, h = default_experiment(root)
    stop = stop if stop_time is None else stop_time
    h = h if step_size is None else step_size
    res = simulate_ssp(str(ssp), stop_time=stop, step_size=h, parameter_set=bindings(ssp, root))
    res = res[: int(round(stop / h))]  # fmpy's accumulated time may take one step more
    out = np.empty(len(res) + 1, dtype=res.dtype)
    out[1:] = res
    out["time"][1:] = (np.arange(len(res)) + 1) * h  # fmpy accumulates time += h
    out[0] = tuple([0.0] + [np.nan] * (len(res.dtype.names) - 1))
    return out
