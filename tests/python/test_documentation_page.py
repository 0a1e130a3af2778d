"""The FMUs' documentation/index.html in a real browser (Debian's headless Chromium, driven by
Playwright with the system browser): the page loads without a console error, every image
decodes to a non-zero size, the data sheet section is there, and a full-page screenshot is kept
under target/doc-screenshots/ for a look."""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

import util

CHROMIUM = Path("/usr/bin/chromium")
SHOTS = util.ROOT / "target" / "doc-screenshots"
# The flags of a browser on a closed network: no background connections, no first-run UI.
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

PAGES = [
    pytest.param(util.FMU, "pilot_valve", True, id="pilot_valve"),
    pytest.param(util.ROOT / "target" / "fmu" / "pump_circuit.fmu", "pump_circuit", False, id="pump_circuit"),
]


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.is_file():
        pytest.fail(f"{CHROMIUM} is missing: apt-get install chromium (run-tests.sh does)", pytrace=False)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        yield b
        b.close()


@pytest.mark.parametrize("fmu,name,has_datasheet", PAGES)
def test_page_loads_cleanly_and_every_image_decodes(browser, tmp_path, fmu, name, has_datasheet):
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing: cargo run --release -p fmu-packaging", pytrace=False)
    page_file = tmp_path / f"{name}.html"
    page_file.write_bytes(zipfile.ZipFile(fmu).read("documentation/index.html"))
    page = browser.new_page(viewport={"width": 1100, "height": 900})
    problems = []
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type in ("error", "warning") else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.on("requestfailed", lambda r: problems.append(f"request failed: {r.url}"))
    page.goto(page_file.as_uri(), wait_until="load")
    images = page.evaluate(
        """async () => {
            const out = [];
            for (const img of document.images) {
                let decoded = true;
                try { await img.decode(); } catch (e) { decoded = false; }
                const r = img.getBoundingClientRect();
                out.push({alt: img.alt, decoded, w: img.naturalWidth, h: img.naturalHeight,
                          shownW: r.width, shownH: r.height});
            }
            return out;
        }"""
    )
    SHOTS.mkdir(parents=True, exist_ok=True)
    shot = SHOTS / f"{name}.png"
    page.screenshot(path=str(shot), full_page=True)
    page.close()
    assert problems == [], problems
    bad = [i for i in images if not (i["decoded"] and i["w"] > 0 and i["h"] > 0 and i["shownW"] > 0 and i["shownH"] > 0)]
    assert bad == [], bad
    assert shot.stat().st_size > 10_000, "the screenshot is (nearly) empty"
    if has_datasheet:
        html = page_file.read_text()
        assert 'id="datasheet"' in html
        alts = " ".join(i["alt"] for i in images)
        for what in ("p-Q curves", "stability map", "S1 transient"):
            assert what in alts, f"no {what!r} picture among {alts!r}"


def test_the_valve_page_reads_in_a_valve_makers_order_and_is_self_contained(browser, tmp_path):
    """The sections in the order a data sheet has them (what it is, connecting it, setting it,
    the data sheet, limits, importer quirks, then the equations); every link points to an
    anchor of the page or to a file inside the FMU; and the page names no repository file a
    user of the FMU does not have."""
    fmu = util.FMU
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing: cargo run --release -p fmu-packaging", pytrace=False)
    files = set(zipfile.ZipFile(fmu).namelist())
    page_file = tmp_path / "documentation" / "index.html"
    page_file.parent.mkdir()
    page_file.write_bytes(zipfile.ZipFile(fmu).read("documentation/index.html"))
    page = browser.new_page()
    page.goto(page_file.as_uri(), wait_until="load")
    ids = page.evaluate("() => [...document.querySelectorAll('h2')].map(h => h.id)")
    links = page.evaluate("() => [...document.querySelectorAll('a[href]')].map(a => a.getAttribute('href'))")
    anchors = set(page.evaluate("() => [...document.querySelectorAll('[id]')].map(e => e.id)"))
    text = page.evaluate("() => document.body.innerText")
    page.close()
    order = ["what", "connecting", "setting", "datasheet", "limits", "quirks", "equations"]
    assert [i for i in ids if i in order] == order, ids
    assert ids.index("equations") > ids.index("quirks"), ids
    for href in links:
        if href.startswith("#"):
            assert href[1:] in anchors, f"link to a missing anchor {href}"
        else:
            assert "://" not in href, f"a link off the FMU: {href}"
            target = str(Path("documentation", href)).replace("documentation/../", "")
            assert target in files, f"link to {href}, which the FMU lacks"
    for repo_only in ("docs/model.md", "docs/defaults.md", "README", "tests/python", "crates/"):
        assert repo_only not in text, f"the page points into the repository: {repo_only!r}"
