"""Freeing a logged instance leaves no dangling logger callback: a later message of any
instance must not crash the process (pytest included). fmpy's C logger proxy keeps one
process-wide pointer to a Python callback; util.Slave used to register a callback per
instance there, so once that instance was freed the next message of any instance (fmpy's own
default callbacks go through the same proxy) called freed memory: SIGSEGV, which killed pytest
midway. util.logged_callbacks now registers one callback for the process's life and dispatches.

The reproduction runs in a subprocess, so that a crash fails this test instead of ending the
session: a logged instance that receives a message and is freed; then fmpy.simulate_fmu with a
parameter the FMU rejects (V = -1, an error it logs through fmpy's default callbacks) and with
V = 1e-12; and two logged instances alive at once, each of which must get its own messages.
"""

import subprocess
import sys
import textwrap
from pathlib import Path

SCRIPT = textwrap.dedent(
    """
    import gc, sys
    sys.path.insert(0, {here!r})
    import util
    from fmpy import extract, read_model_description, simulate_fmu
    from fmpy.fmi1 import FMICallException

    md = read_model_description(str(util.FMU))
    d = extract(str(util.FMU))

    log = util.LogCapture()
    s = util.Slave(d, md, name="logged", logger=log, debug_logging=True)
    s.init()
    try:
        s.set(av=-1.0)
    except FMICallException:
        pass
    s.free()
    print("logged instance got the av error:", "invalid input av" in log.text(), flush=True)
    del s, log
    gc.collect()

    for v in (-1.0, 1e-12):
        try:
            simulate_fmu(d, model_description=md, start_values={{"V": v}}, stop_time=0.01)
            print(f"V = {{v}}: ran", flush=True)
        except FMICallException as e:
            print(f"V = {{v}}: {{e}}", flush=True)

    logs = [util.LogCapture(), util.LogCapture()]
    both = [util.Slave(d, md, name=f"s{{i}}", logger=logs[i], debug_logging=True) for i in (0, 1)]
    for b in both:
        b.init()
    try:
        both[1].set(xmax=-1.0)
    except FMICallException:
        pass
    for b in both:
        b.free()
    print("xmax error logged by instance 0, 1:", ["xmax" in g.text() for g in logs], flush=True)
    print("survived", flush=True)
    """
)


def test_no_crash_after_a_logged_instance_is_freed(fmu_path):
    here = str(Path(__file__).resolve().parent)
    r = subprocess.run([sys.executable, "-c", SCRIPT.format(here=here)], capture_output=True,
                       text=True, timeout=120, check=False)
    print(r.stdout, r.stderr)
    assert r.returncode == 0, f"exit {r.returncode} (-11: SIGSEGV)\n{r.stdout}\n{r.stderr}"
    out = r.stdout
    assert "survived" in out
    assert "logged instance got the av error: True" in out
    # the rejected V reached fmpy's default printLogMessage, not a freed callback
    assert "invalid parameter V = -1" in out, out
    assert "V = 1e-12: " in out
    assert "xmax error logged by instance 0, 1: [False, True]" in out
