"""README.md and docs/: size, links, and generated blocks equal to what ``make docs`` makes.

The generator is docs/generate.py (findings: docs/findings.py). Blocks whose source is committed
(the parameter table, the bench tables) are compared with a fresh generation; the findings come
from a run's results/, which is not committed, so their generator is tested on a synthetic run.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(DOCS))

import findings  # noqa: E402
import generate  # noqa: E402

README = ROOT / "README.md"
PAGES = [README, *sorted(DOCS.glob("*.md"))]
README_LIMIT = 16_000
BENCHMARKS_LIMIT = 25_000  # bytes of docs/benchmarks.md
FINDINGS_BLOCKS = {"findings:run", "findings:tally", "findings:holds", "findings:fails", "findings:undecided",
                   "findings:checks", "findings:windows",
                   "findings:cost", "findings:context",
                   "findings:shear_off", "findings:sensitivity", "findings:size_law", "findings:fronts",
                   "findings:external"}


def _text(path: Path) -> str:
    return path.read_text(encoding="utf-8")


def _links(path: Path) -> list[str]:
    """Relative link targets of a Markdown page (no URLs, no pure anchors), anchors cut."""
    targets = re.findall(r"\]\(([^)\s]+)\)", _text(path))
    return [t.split("#", 1)[0] for t in targets if not re.match(r"[a-z]+:", t) and not t.startswith("#")]


def _prose(text: str) -> str:
    """``text`` without generated blocks, fenced code and inline code spans."""
    text = re.sub(r"<!-- ([a-z_]+:[a-z_0-9]+) -->.*?<!-- /\1 -->", "", text, flags=re.S)
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return re.sub(r"`[^`]*`", "", text)


# ----------------------------------------------------------------------------------- the pages
def test_readme_is_at_most_16000_characters():
    assert len(_text(README)) <= README_LIMIT, f"README.md has {len(_text(README))} characters (limit {README_LIMIT})"


def test_benchmarks_page_is_at_most_25_kb():
    size = len((DOCS / "benchmarks.md").read_bytes())
    assert size <= BENCHMARKS_LIMIT, f"docs/benchmarks.md has {size} bytes (limit {BENCHMARKS_LIMIT})"


def test_readme_links_the_docs_pages():
    linked = {t for t in _links(README) if t.startswith("docs/") and t.endswith(".md")}
    assert linked >= {"docs/model.md", "docs/simulator.md", "docs/benchmarks.md", "docs/findings.md",
                      "docs/cluster.md", "docs/cli.md", "docs/code-map.md", "docs/design-notes.md"}


def test_every_path_in_the_code_map_exists():
    """docs/code-map.md names files by their path from the repository root: each must be there."""
    paths = re.findall(r"`((?:src|workflow|config|benchmarks|docs|tests)/[^`\s]*)`", _text(DOCS / "code-map.md"))
    assert len(paths) > 20, paths
    missing = [p for p in paths if not (ROOT / p).exists()]
    assert not missing, f"docs/code-map.md names paths that do not exist: {missing}"


def test_study_page_states_the_schema_defaults(tmp_path):
    """docs/study.md's default column for the scene keys is what a study without them runs."""
    import yaml

    from frontpile.study import load_study

    f = tmp_path / "mini.yaml"
    f.write_text("name: mini\ngrid: {k_on0: [1, 3]}\n")
    spec = load_study(f, {}, ROOT / "workflow" / "schemas", "exact", "auto").spec
    rows = dict(re.findall(r"^\| `(\w+)` \|.*\| `([^`]*)` \|$", _text(DOCS / "study.md"), flags=re.M))
    for key in ("trajectories", "batch_size", "u_max", "stop_after_peaks", "min_phase4_peaks", "record"):
        assert key in rows, f"docs/study.md has no default for {key}"
        assert yaml.safe_load(rows[key]) == spec[key], (key, rows[key], spec[key])


# ----------------------------------------------------------------------------------- tracked files
def _tracked_text_files() -> dict[str, str]:
    """path -> text of every file git tracks (as the work tree holds it), binary files left out."""
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        pytest.skip("not a git checkout")
    files = {}
    for name in filter(None, out.decode().split("\0")):
        try:
            files[name] = (ROOT / name).read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue
    return files


#: the top folders of a machine's own paths (a checkout, a venv, a home, one run's scratch);
#: spelt apart so that this file does not match itself
_MACHINE_DIRS = ("work", "root", "home", "tmp")
_ABS_PATH = re.compile(r"(?<![\w.~$})/])/(?:" + "|".join(_MACHINE_DIRS) + r")/[^\s`'\")]*")
#: defaults under the system's temporary directory that are no one machine's: the SLURM state dir
_ALLOWED_PATHS = re.compile(r"/tmp/frontpile-slurm\b.*|/tmp/\*")
_DEV_ROUND = re.compile(r"\b(?:sess" + r"ions?|iss" + r"ues?|rou" + r"nds?)\s+#?\d", re.I)


def test_no_tracked_file_names_an_absolute_path_of_a_machine():
    hits = [f"{name}:{text.count(chr(10), 0, m.start()) + 1}: {m.group(0)}"
            for name, text in _tracked_text_files().items() for m in _ABS_PATH.finditer(text)
            if not _ALLOWED_PATHS.fullmatch(m.group(0))]
    assert not hits, "absolute paths of one machine (use a relative path or a required argument):\n" + "\n".join(hits)


def test_no_tracked_file_speaks_of_development_rounds_or_issue_numbers():
    hits = [f"{name}:{text.count(chr(10), 0, m.start()) + 1}: {m.group(0)}"
            for name, text in _tracked_text_files().items() for m in _DEV_ROUND.finditer(text)]
    assert not hits, "the project speaks of itself, not of how it was built:\n" + "\n".join(hits)


def test_the_tracked_file_checks_catch_what_they_forbid():
    assert _ABS_PATH.search("source " + "/" + "work/venv/bin/activate")
    assert _ABS_PATH.search("A = `/" + "home/me/src`")
    assert not _ABS_PATH.search("results/" + "tmp/x and build/" + "work/y")
    assert _ALLOWED_PATHS.fullmatch(_ABS_PATH.search("STATE=${X:-/" + "tmp/frontpile-slurm}").group(0))
    assert _DEV_ROUND.search("measured in sess" + "ion 14") and _DEV_ROUND.search("(iss" + "ue #27)")
    assert not _DEV_ROUND.search("the round-off of 14 terms") and not _DEV_ROUND.search("issues/469")


# ----------------------------------------------------------------------------------- setup costs
def test_costs_block_renders_measured_rows_and_names_the_unmeasured(tmp_path):
    f = tmp_path / "costs.json"
    f.write_text(json.dumps({"runs": {"make venv": {"wall_s": 125.4, "disk_added_bytes": 812e6, "date": "D",
                                                    "cpu": "CPU", "cores": 2, "git_commit": "abc", "state": "fresh checkout"}}}))
    block = generate.costs_block(f)
    assert "| `make venv` | 2 min 05 s | 812 MB | D, CPU (2 cores), commit abc, fresh checkout |" in block
    assert "| `make test` | not measured yet | - | `python benchmarks/bench_costs.py -- make test` |" in block
    assert generate.costs_block(tmp_path / "none.json").count("not measured yet") == len(generate.COST_COMMANDS)


def test_bench_costs_measures_a_command_and_records_it(tmp_path):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import bench_costs

    out = tmp_path / "costs.json"
    cmd = [sys.executable, "-c", "open('blob', 'wb').write(bytes(200_000))"]
    assert bench_costs.main(["--root", str(tmp_path), "--out", str(out), "--", *cmd]) == 0
    row = next(iter(json.loads(out.read_text())["runs"].values()))
    assert row["disk_added_bytes"] >= 200_000 and row["wall_s"] > 0 and row["state"] == "fresh checkout"
    assert bench_costs.main(["--root", str(tmp_path), "--out", str(out), "--", sys.executable, "-c", "raise SystemExit(3)"]) == 3
    assert len(json.loads(out.read_text())["runs"]) == 1


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_local_link_exists(page):
    missing = [t for t in _links(page) if t and not (page.parent / t).exists()]
    assert not missing, f"{page.relative_to(ROOT)} links missing files: {missing}"


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_no_page_cites_the_uncommitted_MODEL_md(page):
    assert "MODEL.md" not in _text(page), f"{page.name} cites MODEL.md; the model is docs/model.md"


def test_model_page_covers_every_option_parameter():
    """docs/model.md decides every modelling choice: each choice parameter and its values appear."""
    from frontpile.params import PARAMETERS

    text = _text(DOCS / "model.md")
    for spec in PARAMETERS.values():
        if spec.choices:
            for value in spec.choices:
                assert f"{spec.name}={value}" in text or f"`{value}`" in text, (spec.name, value)


# ----------------------------------------------------------------------------------- generated blocks
def test_blocks_from_committed_sources_are_up_to_date():
    """The parameter table (frontpile.params) and the bench tables (benchmarks/bench_results.md)."""
    for page, blocks in generate.expected(results=None).items():
        have = generate.read_blocks(_text(page))
        for name, body in blocks.items():
            assert name in have, f"{page.name} lost its block {name}"
            assert have[name] == body.strip("\n"), f"{page.name}: block {name} is stale; run `make docs`"


def test_regenerate_check_mode_reports_nothing_to_change():
    assert generate.regenerate(results=None, check=True) == []


def test_every_block_on_a_page_is_one_the_generator_writes():
    known = (set(generate.BENCH_SECTIONS) | set(generate.NOTES_SECTIONS) | set(generate.DESIGN_SECTIONS)
             | set(generate.CLUSTER_SECTIONS) | FINDINGS_BLOCKS
             | {"parameters", "findings:tally", "claims:tally", "claims:ledger", "solver:model", "setup:costs",
                "cluster:requests", "cluster:jobs", "cluster:memory", "mutation:score", "mutation:equivalent"})
    for page in PAGES:
        unknown = set(generate.read_blocks(_text(page))) - known
        assert not unknown, f"{page.name} has blocks no generator writes: {unknown}"


def test_bench_tables_live_in_one_place():
    pages = {**{n: "benchmarks.md" for n in generate.BENCH_SECTIONS},
             **{n: "design-notes.md" for n in (*generate.NOTES_SECTIONS, *generate.DESIGN_SECTIONS)},
             **{n: "cluster.md" for n in generate.CLUSTER_SECTIONS}}
    for name, page in pages.items():
        holders = [p.name for p in PAGES if name in generate.read_blocks(_text(p))]
        assert holders == [page], (name, holders)


def test_each_bench_section_holds_one_current_table():
    """A section of bench_results.md is one measurement: one first line naming its run, not a series."""
    for path in (generate.BENCH_RESULTS, generate.DESIGN_RESULTS):
        for part in re.split(r"^## ", _text(path), flags=re.M)[1:]:
            title, _, body = part.partition("\n")
            runs = re.findall(r"^(?:\*\*[^*]+\*\* )?Measured ", body, flags=re.M)
            limit = 2 if title.startswith("Engines side by side") else 1  # engines and scaling: two parts
            assert 1 <= len(runs) <= limit, (path.name, title, len(runs))


def test_replace_block_names_the_page_when_markers_are_missing():
    with pytest.raises(ValueError, match="page.md: needs exactly one block <!-- bench:dt -->"):
        generate.replace_block("no markers here\n", "bench:dt", "x", where="page.md")


def test_bench_blocks_fail_clearly_on_a_missing_section(tmp_path):
    f = tmp_path / "bench_results.md"
    f.write_text("# Speed\n\n## Deterministic accuracy (F_0)\n\nA\n\n## Engines side by side\n\nB\n")
    with pytest.raises(ValueError, match=r"Time-step accuracy.*bench:dt"):
        generate.bench_blocks(f)


# ----------------------------------------------------------------------------------- findings
def test_findings_prose_holds_no_typed_number():
    """Numbers on docs/findings.md come from generated blocks; digits inside names (F_0T, k_on0,
    Q4, Phase 4) and code spans are not numbers."""
    prose = re.sub(r"Phase[- ]4", "Phase", _prose(_text(DOCS / "findings.md")))
    numbers = re.findall(r"(?<![A-Za-z_\d.])\d[\d.,]*", prose)
    assert not numbers, f"docs/findings.md has typed numbers outside generated blocks: {numbers}"


def test_findings_page_has_every_findings_block():
    assert set(generate.read_blocks(_text(DOCS / "findings.md"))) >= FINDINGS_BLOCKS


def test_readme_tally_and_findings_tally_come_from_one_run():
    short = generate.read_blocks(_text(README)).get("findings:tally", "")
    full = generate.read_blocks(_text(DOCS / "findings.md")).get("findings:tally", "")
    pick = re.compile(r"\*\*(\d+) of (\d+)\*\*")
    assert (pick.search(short) is None) == (pick.search(full) is None)
    if pick.search(full):
        assert pick.search(short).groups() == pick.search(full).groups()


def _fake_ledger(root: Path, drop: str | None = None) -> None:
    import findings_claims

    base = {"where": "Abstract", "rule": "linear", "quantity": "slope ratio", "test": "at_least", "threshold": 0.7,
            "visible": False, "data": "paper", "repeats": "", "note": "a note", "verdict_half": "holds",
            "verdict_double": "fails"}
    rows = [
        {**base, "id": "fs_linear_thin", "kind": "trend", "class": "paper", "quote": "F_S increases linearly",
         "value": 0.4, "lo": 0.3, "hi": 0.5, "verdict": "fails", "verdict_half": "undecided"},
        {**base, "id": "abstract_linear", "kind": "trend", "class": "paper", "quote": "linearly", "value": 0.4,
         "lo": 0.3, "hi": 0.5, "verdict": "fails", "repeats": "fs_linear_thin"},
        {**base, "id": "saturation_thin", "kind": "trend", "class": "paper", "quote": "saturates", "value": 0.1,
         "lo": 0.05, "hi": 0.2, "test": "at_most", "threshold": 0.25, "verdict": "holds"},
        {**base, "id": "fronts_grow_with_L", "kind": "trend", "class": "paper", "quote": "more fronts", "value": 1.6,
         "lo": 0.9, "hi": 2.5, "threshold": 1.5, "verdict": "undecided"},
        {**base, "id": "geckos", "kind": "shape", "class": "paper", "quote": "like geckos", "rule": "",
         "value": np.nan, "lo": np.nan, "hi": np.nan, "test": "", "threshold": np.nan, "verdict": "not testable",
         "note": "an analogy", "verdict_half": "", "verdict_double": ""},
        {**base, "id": "kendall", "kind": "number", "class": "input", "quote": "F_0T = 130 pN", "rule": "value",
         "value": 0.99, "lo": 0.99, "hi": 0.99, "test": "within", "threshold": 0.02, "verdict": "holds"},
    ]
    df = pd.DataFrame(rows).reindex(columns=list(findings_claims.LEDGER_COLUMNS))
    if drop:
        df = df.drop(columns=[drop])
    df.to_csv(root / "paper_check.csv", index=False)


def _fake_run(root: Path, drop: str | None = None) -> Path:
    from frontpile.io import write_parquet_atomic

    rows = [
        {"check": "kendall", "quantity": "F_0T (pN)", "paper": "130", "ours": 129.1, "tolerance": 0.02,
         "holds": "yes", "scenes": "thin_curves"},
        {"check": "slope_thin", "quantity": "slope", "paper": "0.0073", "ours": 0.002, "ours_lo": 0.001,
         "ours_hi": 0.003, "tolerance": 0.3, "holds": "no", "scenes": "thin_L"},
        {"check": "velocity", "quantity": "rho", "paper": "< 0", "ours": np.nan, "tolerance": 0.0, "holds": "n/a",
         "scenes": "velocity"},
        {"check": "context_slope_F_s_thin", "quantity": "slope", "paper": "0.0073", "ours": 0.004,
         "tolerance": 0.3, "holds": "context", "scenes": "thin_L"},
    ]
    df = pd.DataFrame(rows).reindex(columns=list(findings.CHECK_COLUMNS))
    df["rule"], df["note"] = "a rule", "a note"
    if drop:
        df = df.drop(columns=[drop])
    root.mkdir(parents=True, exist_ok=True)
    df.to_csv(root / "paper_context.csv", index=False)
    _fake_ledger(root)
    summ = pd.DataFrame({"L": [1500.0, 3000.0], "d": 10.0, "H": 100.0, "F0T_pN": 129.1, "n_run": [100, 30],
                         "F_S": [270.0, 340.0], "F_S_lo": [260.0, 330.0], "F_S_hi": [280.0, 350.0],
                         "F_s_mean": [450.0, 600.0], "F_s_lo": [440.0, 590.0], "F_s_hi": [460.0, 610.0],
                         "wall_s": [10.0, 20.0]})
    d = root / "data" / "summary" / "scene=thin_L"
    d.mkdir(parents=True)
    write_parquet_atomic(summ, d / "summary.parquet", {"git_commit": "0123456789abcdef", "frontpile_version": "9.9"})
    return root


def test_findings_from_a_run(tmp_path):
    b = findings.blocks(_fake_run(tmp_path / "results"))
    assert "**1 of 3** hold, 1 fail, 1 are undecided" in b["findings:tally"]  # the repeat counted once
    assert "**4** statements" in b["findings:tally"] and "1 of 1 checks of the inputs hold" in b["findings:tally"]
    assert "[`fs_linear_thin`](claims.md#fs_linear_thin)" in b["findings:fails"]
    assert "slope ratio = 0.4 (0.3 to 0.5); statement at least 0.7" in b["findings:fails"]
    assert "abstract_linear" not in b["findings:fails"] and "`saturation_thin`" in b["findings:holds"]
    assert "`fronts_grow_with_L`" in b["findings:undecided"] and "geckos" not in b["findings:undecided"]
    assert "`0123456789ab`" in b["findings:run"] and "frontpile 9.9" in b["findings:run"]
    assert "130 trajectories" in b["findings:run"] and "modification time" in b["findings:run"]
    assert "0.002 (0.001 to 0.003)" in b["findings:checks"] and "| 0.27 |" in b["findings:checks"]
    assert "context_slope_F_s_thin" in b["findings:context"]
    assert "`slope_thin`" in b["findings:windows"] and "`velocity`" not in b["findings:windows"]
    assert "| thin_L | 2 | 130 | 30 | 100% |" in b["findings:cost"]
    assert "no overlay" in b["findings:run"]
    (tmp_path / "results" / "overlays.txt").write_text("# overlays\nconfig/sensitivity.yaml\n")
    assert "`config/sensitivity.yaml`" in findings.blocks(tmp_path / "results")["findings:run"]
    assert b["findings:shear_off"].count("| `slope_thin` | thin_L |") == 2
    assert "make sensitivity" in b["findings:sensitivity"]  # no sensitivity.csv in this run
    # no `make extended` figures in this run: their blocks are left as an earlier extended run wrote them
    assert "findings:size_law" not in b and "findings:fronts" not in b
    assert b["findings:external"].count("**External reference:") == 2
    assert "This run's F_S (thin_L): 270 at L = 150 d, 340 at L = 300 d." in b["findings:external"]
    claims = findings_claims_blocks(tmp_path / "results")["claims"]
    assert "### abstract_linear" in claims["claims:ledger"] and "repeats [`fs_linear_thin`]" in claims["claims:ledger"]
    assert "Not testable: an analogy" in claims["claims:ledger"]
    assert "**fails** (at 0.5x the threshold: undecided; at 2x: fails)" in claims["claims:ledger"]


def findings_claims_blocks(results):
    import findings_claims

    return findings_claims.blocks(results)


def test_size_law_and_fronts_blocks_from_a_run(tmp_path):
    import findings_size

    run = _fake_run(tmp_path / "results")
    (run / "figures").mkdir()
    pd.DataFrame([{"H_nm": 100.0, "H_d": 10.0, "series": "threshold, L = 1000-5000 d", "statistic": "F_S",
                   "slope": 0.0012, "stderr": 0.0003, "intercept": 2.0, "r": 0.97, "n_L": 3, "L_d": "1000 2000 3000",
                   "trajectories": "10 10 4", "paper_slope": 0.0073, "ours_over_paper": 0.16}]).to_csv(
        run / "figures" / "size_law.csv", index=False)
    census = pd.DataFrame([{"scene": "bell_L_fronts", "point": "L~1500", "breaking": "bell", "H_d": 10.0,
                            "L_d": 150.0, "trajectories": 5, "profiles": 15, "F_over_F0T": 2.5,
                            "fronts_per_profile": 1.5, "fronts_per_1000d": 10.0, "force_per_front_over_F0T": 1.2,
                            "share_in_fronts": 0.8, "front_length_d": 40.0}])
    census.to_csv(run / "figures" / "fronts_L.csv", index=False)
    b = findings.blocks(run)
    assert "| threshold, L = 1000-5000 d | F_S | 1000 2000 3000 | 0.0012 ± 0.0003 | 0.97 | 0.16 |" in b["findings:size_law"]
    assert "| thin_L | threshold | 10 | 150 | 100 | 270 (260 to 280) |" in b["findings:size_law"]
    assert "| bell_L_fronts | bell | 150 | 5 | 15 | 2.5 | 1.5 | 10 | 1.2 | 0.8 | 40 |" in b["findings:fronts"]
    assert "From the run of commit `0123456789ab`" in b["findings:size_law"]
    (run / "paper_check.csv").unlink()  # `make extended`'s figures alone: the size-law blocks only
    only = generate.expected(run)[generate.HERE / "findings.md"]
    assert set(only) == {"findings:size_law", "findings:fronts", "findings:external"}
    assert only["findings:size_law"] == b["findings:size_law"]
    (run / "figures" / "size_law.csv").unlink()  # a run without the size-law figure leaves its block alone
    assert set(findings_size.blocks(run, *findings.read_summaries(run))) == {"findings:fronts", "findings:external"}
    census.drop(columns=["share_in_fronts"]).to_csv(run / "figures" / "fronts_L.csv", index=False)
    with pytest.raises(KeyError, match=r"fronts_L.csv: column\(s\) share_in_fronts missing"):
        findings_size.fronts(run)


@pytest.mark.parametrize("column", ["holds", "paper", "scenes"])
def test_findings_fail_clearly_on_a_missing_column(tmp_path, column):
    with pytest.raises(KeyError, match=rf"paper_context.csv: column\(s\) {column} missing"):
        findings.blocks(_fake_run(tmp_path / "results", drop=column))


@pytest.mark.parametrize("column", ["verdict", "repeats"])
def test_ledger_blocks_fail_clearly_on_a_missing_column(tmp_path, column):
    root = _fake_run(tmp_path / "results")
    _fake_ledger(root, drop=column)
    with pytest.raises(KeyError, match=rf"paper_check.csv: column\(s\) {column} missing"):
        findings.blocks(root)


def test_generator_writes_findings_into_copies_of_the_pages(tmp_path, monkeypatch):
    """regenerate() with a run fills docs/findings.md and the README tally (on copies)."""
    run = _fake_run(tmp_path / "results")
    for page in ("README.md", "docs/findings.md", "docs/claims.md", "docs/benchmarks.md", "docs/design-notes.md",
                 "docs/testing.md"):
        (tmp_path / "repo" / page).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "repo" / page).write_text(_text(ROOT / page))
    monkeypatch.setattr(generate, "ROOT", tmp_path / "repo")
    monkeypatch.setattr(generate, "HERE", tmp_path / "repo" / "docs")
    changed = generate.regenerate(run)
    assert tmp_path / "repo" / "docs" / "findings.md" in changed
    fb = generate.read_blocks(_text(tmp_path / "repo" / "docs" / "findings.md"))
    assert "**1 of 3**" in fb["findings:tally"]
    assert "**1 of 3**" in generate.read_blocks(_text(tmp_path / "repo" / "README.md"))["findings:tally"]
    assert generate.regenerate(run, check=True) == []


def test_copy_figure_downscales_the_runs_fig1(tmp_path, monkeypatch):
    from PIL import Image

    (tmp_path / "results" / "figures").mkdir(parents=True)
    Image.new("RGB", (1800, 1200), "white").save(tmp_path / "results" / "figures" / "fig1.png")
    monkeypatch.setattr(generate, "FIGURE", ("figures/fig1.png", tmp_path / "img" / "fig1.png"))
    out = generate.copy_figure(tmp_path / "results", width_px=900)
    with Image.open(out) as im:
        assert im.size == (900, 600)
    assert generate.copy_figure(tmp_path / "nothing") is None


# ----------------------------------------------------------------------------------- names on the pages
def _code_of(page: Path) -> list[str]:
    """The code a page shows (fenced blocks and inline code spans), generated blocks left out."""
    text = re.sub(r"<!-- ([a-z_]+:[a-z_0-9]+) -->.*?<!-- /\1 -->", "", _text(page), flags=re.S)
    fenced = re.findall(r"```.*?```", text, flags=re.S)
    return fenced + re.findall(r"`([^`\n]+)`", re.sub(r"```.*?```", "", text, flags=re.S))


def _named(pattern: str, group: int = 1) -> dict[str, set[str]]:
    """page name -> the names ``pattern`` finds in its code."""
    rx = re.compile(pattern)
    return {p.name: {m.group(group) for code in _code_of(p) for m in rx.finditer(code)} for p in PAGES}


def _missing(named: dict[str, set[str]], known) -> dict[str, list[str]]:
    return {page: sorted(n for n in names if not known(n)) for page, names in named.items()
            if any(not known(n) for n in names)}


def test_every_make_target_a_page_names_exists():
    targets = set(re.findall(r"^([a-z][\w-]*):", _text(ROOT / "Makefile"), flags=re.M))
    named = _named(r"(?<![\w-])make ([a-z][\w-]*)")
    assert sum(map(len, named.values())) > 10, named
    missing = _missing(named, targets.__contains__)
    assert not missing, f"pages name make targets the Makefile does not have: {missing}"


#: options of programs that are not this repository's nor Snakemake's, as the pages use them
_OTHER_TOOLS_FLAGS = {"--me", "--name", "--states", "--noheader", "--format"}  # squeue, scancel


def _known_flags() -> set[str]:
    """Every option string of this repository's Python (argparse calls, argument lists), Snakemake's
    command line (its plugins' included) and the few other tools the pages call."""
    flags = set(_OTHER_TOOLS_FLAGS)
    for top in ("src", "benchmarks", "workflow", "docs", ".ci"):  # not tests/: they name wrong ones on purpose
        for f in (ROOT / top).rglob("*.py"):
            flags |= set(re.findall(r"""["'](--[a-z][\w-]*)["'=]""", f.read_text(encoding="utf-8")))
    flags |= set(re.findall(r"(?<![\w-])(--[a-z][\w-]*)", _text(ROOT / "Makefile")))
    try:
        from snakemake.cli import get_argument_parser
    except ImportError:
        pytest.skip("snakemake is not installed (the workflow extra)")
    flags |= {o for a in get_argument_parser()._actions for o in a.option_strings}
    return flags


def test_every_command_line_flag_a_page_names_exists():
    named = _named(r"(?<![\w-])(--[a-z][\w-]*)")
    assert sum(map(len, named.values())) > 20, named
    missing = _missing(named, _known_flags().__contains__)
    assert not missing, f"pages name options no program here takes: {missing}"


def _yaml_keys(node, out: set[str]) -> set[str]:
    if isinstance(node, dict):
        for k, v in node.items():
            out.add(str(k))
            _yaml_keys(v, out)
    elif isinstance(node, list):
        for v in node:
            _yaml_keys(v, out)
    return out


def _known_config_keys() -> set[str]:
    """Keys of the config schema and study schema (every property), the config files, the profiles."""
    import yaml

    keys: set[str] = set()
    files = [*(ROOT / "workflow" / "schemas").glob("*.yaml"), *(ROOT / "config").rglob("*.yaml"),
             *(ROOT / "profiles").rglob("*.yaml")]
    for f in files:
        _yaml_keys(yaml.safe_load(f.read_text(encoding="utf-8")), keys)
    return keys


def _prose_with_code(text: str) -> str:
    """``text`` without generated blocks and fenced code (inline code kept)."""
    text = re.sub(r"<!-- ([a-z_]+:[a-z_0-9]+) -->.*?<!-- /\1 -->", "", text, flags=re.S)
    return re.sub(r"```.*?```", "", text, flags=re.S)


#: a rule's directives, which the pages name like keys (`benchmark:`)
_SNAKEMAKE_DIRECTIVES = {"input", "output", "params", "resources", "group", "script", "shell", "run", "log", "benchmark",
                         "threads"}


def test_every_config_key_a_page_names_exists():
    """A code span ``key:`` or ``key: value`` (one colon) names a config, study or profile key."""
    rx = re.compile(r"^([a-z_][\w-]*):(?: [^:]*)?$")
    named = {p.name: {m.group(1) for code in _code_of(p) if (m := rx.match(code.strip()))} for p in PAGES}
    # ... and prose that calls a code span a key: "config key `solver:`", "`bench` key", "keys (`grid`"
    said = re.compile(r"\bkeys?,? `([a-z_][\w-]*):?`|`([a-z_][\w-]*):?` keys?\b|\bkeys? \(`([a-z_][\w-]*)`")
    for p in PAGES:
        named[p.name] |= {"".join(m) for m in said.findall(_prose_with_code(_text(p)))}
    # ... and the first column of the study page's two key tables (before its "What you get")
    study = _text(DOCS / "study.md").split("## What you get")[0]
    named["study.md"] |= set(re.findall(r"^\| `([a-z_]+)` \|", study, flags=re.M))
    assert sum(map(len, named.values())) > 10, named
    known = _known_config_keys() | _SNAKEMAKE_DIRECTIVES
    missing = _missing(named, known.__contains__)
    assert not missing, f"pages name config keys that no schema, config or profile has: {missing}"


_REPO_PATH = re.compile(r"(?<![\w./~-])((?:src|workflow|config|benchmarks|docs|tests|profiles|requirements|\.ci)"
                        r"/[\w./<>*{},-]*)")


def _path_exists(path: str) -> bool:
    """A path exists, a placeholder (<name>) or a glob standing for at least one file."""
    path = path.rstrip(".,")
    pattern = re.sub(r"<[^>]+>", "*", path)
    alternatives = re.match(r"(.*)\{([^}]*)\}(.*)", pattern)
    if alternatives:
        head, alts, tail = alternatives.groups()
        return all(_path_exists(head + a + tail) for a in alts.split(","))
    if "*" in pattern:
        return any(ROOT.glob(pattern.rstrip("/")))
    return (ROOT / pattern).exists()


def test_every_repository_path_a_page_names_exists():
    named = _named(_REPO_PATH.pattern)
    assert sum(map(len, named.values())) > 50, named
    missing = _missing(named, _path_exists)
    assert not missing, f"pages name repository paths that do not exist: {missing}"


def _resolves(dotted: str) -> bool:
    """``frontpile.a.b`` is a module of the package, or an attribute (chain) of one."""
    import importlib

    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for name in parts[cut:]:
            if not hasattr(obj, name):
                return False
            obj = getattr(obj, name)
        return True
    return False


def test_every_frontpile_name_a_page_names_exists():
    """Dotted names of the package a page cites (``frontpile.operators.cost_model.choose``) resolve."""
    named = _named(r"\b(frontpile(?:\.[A-Za-z_]\w*)+)")
    assert sum(map(len, named.values())) > 30, named
    missing = _missing(named, _resolves)
    assert not missing, f"pages name frontpile modules or functions that do not exist: {missing}"


def test_the_page_name_checks_catch_what_they_forbid():
    assert not _path_exists("src/frontpile/no_such_module.py") and _path_exists("workflow/report/<name>.rst")
    assert _path_exists("src/frontpile/{io,plan}.py") and not _path_exists("src/frontpile/{io,nope}.py")
    assert _resolves("frontpile.operators.cost_model.choose") and not _resolves("frontpile.operators.cost_model.chose")
    assert _resolves("frontpile.trajectory.Trajectory.summary") and not _resolves("frontpile.nowhere")
    assert "--u-max" in _known_flags() and "--u-maximum" not in _known_flags()
    assert "u_max" in _known_config_keys() and "u_maximum" not in _known_config_keys()


def test_cli_page_lists_every_json_key():
    """docs/cli.md names each key `frontpile simulate --json` prints (Trajectory.summary's)."""
    from frontpile import make_params
    from frontpile.simulate import simulate

    keys = set(simulate(make_params({"L": 100, "H": 50, "k_on0": 0})).summary())
    spans = set(re.findall(r"`([^`\n]+)`", _text(DOCS / "cli.md")))
    assert keys <= spans, f"docs/cli.md does not name the --json keys {sorted(keys - spans)}"


def test_pictures_script_draws_the_strip_and_reads_the_phases(tmp_path):
    """docs/pictures.py: the strip picture draws (the trajectory one simulates; `make docs` runs it),
    and Phases 1-3 of a curve without re-attachment are cut where its docstring says."""
    import pictures
    from PIL import Image

    out = pictures.draw_strip(tmp_path / "strip.png")
    with Image.open(out) as im:
        assert im.width >= 800 and "Software" not in im.info
    u = np.array([0.0, 10.0, 10.0, 50.0, 90.0, 100.0, 100.0, 120.0])
    F = np.array([0.0, 100.0, 90.0, 99.0, 100.0, 97.0, 0.0, 0.0])
    assert pictures._phases(u, F, first_break=10.0, u4=100.0) == (10.0, 100.0, 100.0)
    assert pictures._phases(u, F * np.array([1, 1, 1, 1, 1, 0.5, 0, 0]), 10.0, 100.0) == (10.0, 90.0, 100.0)
    text = _text(DOCS / "model.md")
    assert all(f"(img/{p.name})" in text for p in pictures.PICTURES.values())


def test_glossary_defines_the_words_a_newcomer_meets():
    """docs/glossary.md has a row (or a convention) for each term, and README and model.md link it."""
    text = _text(DOCS / "glossary.md")
    rows = {re.split(r"\s*\|\s*", line)[1] for line in text.splitlines() if line.startswith("| ")}
    terms = {"Phase 1", "Phase 2", "Phase 3", "Phase 4", "F_s, F_P", "F_S", "F_0", "F_0T", "F_0B", "K_A", "store",
             "fold", "scene", "overlay", "context row", "point, point id", "prominence", "operator", "term"}
    assert terms <= rows, f"docs/glossary.md lacks rows for {sorted(terms - rows)}"
    for convention in ("**Model parameters are in nm**", "**Point ids are in nm too**", "**`u_max` is in nm on the "
                       "command line and in units of L in a config or a study**", "**`F_mean` has two windows**"):
        assert convention in text, convention
    for page in (README, DOCS / "model.md", DOCS / "cli.md", DOCS / "study.md"):
        assert any(t.endswith("glossary.md") for t in _links(page)), f"{page.name} does not link the glossary"
