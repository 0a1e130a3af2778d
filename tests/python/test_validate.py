"""The packaged FMU passes fmpy's validation and FMU Manipulation Toolbox's check."""

import subprocess
import sys
import zipfile
from pathlib import Path

import util

BIN = Path(sys.executable).parent


def test_fmu_archive_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        assert z.testzip() is None, "corrupt member in the FMU archive"
    assert {
        "modelDescription.xml",
        "binaries/linux64/pilot_valve.so",
        "documentation/index.html",
    } <= names, names
    assert not any(n.startswith("sources/") for n in names), "binary-only FMU expected"


def test_fmpy_validate_reports_no_problem(fmu_path):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(fmu_path)
    assert problems == [], "\n".join(problems)


def test_fmpy_validate_cli(fmu_path):
    out = subprocess.run(
        [str(BIN / "fmpy"), "validate", fmu_path], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stdout + out.stderr
    assert "No problems found" in out.stdout, out.stdout


def test_fmutool_check(fmu_path):
    out = subprocess.run(
        [str(BIN / "fmutool"), "-input", fmu_path, "-check"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    print(out.stdout[-3000:], out.stderr[-3000:])
    assert out.returncode == 0, out.stdout + out.stderr


def test_model_description_capabilities(md):
    cs = md.coSimulation
    assert md.fmiVersion == "2.0"
    assert cs.modelIdentifier == "pilot_valve"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canInterpolateInputs
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert float(md.defaultExperiment.startTime or 0) == 0.0
    assert float(md.defaultExperiment.stopTime) == 0.5
    assert float(md.defaultExperiment.tolerance) == 1e-6
    names = {v.name: v for v in md.modelVariables}
    for n in ["av", "Qp", "Pt"]:
        assert names[n].causality == "input", n
    for n in ["P", "P1", "P2", "x", "y", "vx", "vy", "Q1", "Q2", "Qv", "Qts", "Qtp", "Ql", "Qrv"]:
        assert names[n].causality == "output", n
    # the setting: the set-pressure pair and the screw are tunable parameters; yo is calculated
    # from them (no start value), readable and tunable, never set
    for n in ["p_set", "Q_set", "yo_screw"]:
        assert names[n].causality == "parameter" and names[n].variability == "tunable", n
    assert names["set_by_screw"].causality == "parameter" and names["set_by_screw"].variability == "fixed"
    assert names["yo"].causality == "calculatedParameter" and names["yo"].variability == "tunable"
    assert names["yo"].initial == "calculated" and names["yo"].start is None
    assert float(names["p_set"].start) == util.P_SET and float(names["Q_set"].start) == util.Q_SET
    assert float(names["p_set"].max) == util.P_SET_MAX
    assert names["rho"].variability == "fixed"
