"""docs/VARIABLES.md's variable tables (section "Variables") against the packaged model description:
every input, output and parameter has one row, and each row's value reference, causality or
variability, start value, unit (display unit) and description are the XML's. Regenerate the
rows with `python tests/python/test_readme.py --write` after changing modelDescription/."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "docs" / "VARIABLES.md"
FMU = ROOT / "target" / "fmu" / "pilot_valve.fmu"
ROW = re.compile(r"^\| `([^`]+)` \| (\d+) \|")


def variables():
    from fmpy import read_model_description

    md = read_model_description(str(FMU))
    kinds = ("input", "output", "parameter", "calculatedParameter")
    return [v for v in md.modelVariables if v.causality in kinds]


def row(v):
    kind = {"parameter": v.variability, "calculatedParameter": f"{v.variability}, calculated"}.get(
        v.causality, v.causality
    )
    start = "" if v.start is None else str(v.start)
    unit = v.unit or ""
    if v.displayUnit and v.displayUnit != unit:
        unit = f"{unit} ({v.displayUnit})"
    return f"| `{v.name}` | {v.valueReference} | {kind} | {start} | {unit} | {v.description or ''} |"


def section(text):
    """(start, end) line indices of the section "### Variables" up to the next heading (or the
    end of the file)."""
    lines = text.splitlines()
    a = lines.index("### Variables")
    b = next((i for i in range(a + 1, len(lines)) if lines[i].startswith("#")), len(lines))
    return lines, a, b


def test_variable_tables_are_the_model_description():
    if not FMU.is_file():
        pytest.fail(f"{FMU} is missing: cargo run --release -p fmu-packaging", pytrace=False)
    lines, a, b = section(README.read_text())
    rows = {m.group(1): line for line in lines[a:b] if (m := ROW.match(line))}
    want = {v.name: row(v) for v in variables()}
    assert sorted(rows) == sorted(want), (set(rows) ^ set(want))
    wrong = [f"README: {rows[n]}\nXML:    {want[n]}" for n in want if rows[n] != want[n]]
    assert not wrong, "\n".join(wrong)


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    text = README.read_text()
    lines, a, b = section(text)
    want = {v.name: row(v) for v in variables()}
    have = set()
    last = a
    for i in range(a, b):
        if (m := ROW.match(lines[i])) and m.group(1) in want:
            lines[i] = want[m.group(1)]
            have.add(m.group(1))
            last = i
    # Variables new to the XML: appended after the last row of the section.
    lines[last + 1:last + 1] = [want[n] for n in want if n not in have]
    README.write_text("\n".join(lines) + ("\n" if text.endswith("\n") else ""))
