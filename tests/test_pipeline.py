"""The pipeline end to end: build, no-op, incremental reruns, figure-diff, derived regression, report.

One build per test session (the fixture ``built`` in conftest.py, a copy of the project running its own
src). Baselines live in tests/baselines/ and change only on purpose: ``snakemake && sdfdi baselines``.
"""
import csv
import json
import math
import shutil

import pytest

from sdfdi.project import index
from tests.conftest import BASELINES, ROOT, batches, pipeline_env, snakemake

pytestmark = pytest.mark.pipeline
RMS_TOLERANCE = 1.0   # on the 0-255 scale (matplotlib.testing.compare)


def copy_of(built, tmp_path):
    work = tmp_path / "copy"
    shutil.copytree(built, work, symlinks=True)
    return work


def _planned(result) -> list[str]:
    """The `sdfdi <command> ...` lines a dry run prints (-p), without their options."""
    out = []
    for line in result.stdout.splitlines():
        line = line.strip().removeprefix("Shell command: ")
        if line.startswith("sdfdi "):
            out.append(line.split(" --")[0])
    return sorted(out)


def test_check_report_statuses_equal_expects(built):
    rows = list(csv.DictReader((built / "results/checks/report.csv").open()))
    assert rows and all(r["status"] == r["expect"] for r in rows)
    assert (built / "results/checks/verdicts.txt").read_text().startswith(f"{len(rows)} statuses equal")
    summary = (built / "results/checks/report.md").read_text().splitlines()[2]
    assert f"{len(rows)} values" in summary and "status differs from expect: 0" in summary


def test_every_deviation_carries_the_readings_tried(built):
    """report.csv (and so the HTML and markdown reports) lists the readings tried for every deviation."""
    rows = list(csv.DictReader((built / "results/checks/report.csv").open()))
    deviating = [r for r in rows if r["status"] == "deviates"]
    assert deviating and all(r["tried"].strip() for r in deviating), [r["id"] for r in deviating if not r["tried"]]
    markdown = (built / "results/checks/report.md").read_text()
    assert markdown.count("Readings tried:") >= len(deviating)


def test_every_data_figure_has_a_documented_claim(built):
    rows = list(csv.DictReader((built / "results/checks/report.csv").open()))
    claimed = {f for r in rows for f in r["figure"].split()}
    data = {fid for fid, fig in index(built).figures.items() if fig.spec["kind"] == "data"}
    assert data and data <= claimed, sorted(data - claimed)


def test_no_op_build_has_nothing_to_do_whatever_the_interpreter_path(built):
    for module in (True, False):       # `python -m snakemake` and the `snakemake` console script
        result = snakemake(built, "-n", module=module)
        assert "Nothing to be done" in result.stdout + result.stderr, result.stdout[-2000:]


def test_changing_a_scenario_reruns_only_what_depends_on_it(built, tmp_path):
    work = copy_of(built, tmp_path)
    scenario = work / "config/scenarios/ch4/ex4_2.yaml"
    scenario.write_text(scenario.read_text().replace("value: 3}", "value: 3.5}"))
    planned = _planned(snakemake(work, "-n", "-p", "--rerun-triggers", "mtime"))
    simulations, figure_batches = batches(work)
    [batch] = [ids for ids in simulations.values() if "ex4_2" in ids]
    [simulate] = [p.split()[2:] for p in planned if p.startswith("sdfdi simulate")]      # its batch only
    assert simulate == [f"config/scenarios/ch4/{s}.yaml" for s in batch], planned
    project = index(work)
    drawing = [ids for ids in figure_batches.values()                     # the figure batches drawing one of them
               if any(set(batch) & {*project.figures[f].traces, *project.figures[f].derived,
                                    *project.claims.get(f, ())} for f in ids)]
    figures = [[w.split("/")[-1][:-5] for w in p.split()[2:]] for p in planned if p.startswith("sdfdi figure")]
    assert sorted(figures) == sorted(drawing) and any("fig4_2" in ids for ids in figures), planned
    assert {p.split()[1] for p in planned} == {"simulate", "figure", "check", "verdicts", "report"}, planned


def test_changing_one_figure_spec_redraws_its_batch_only(built, tmp_path):
    work = copy_of(built, tmp_path)
    spec = work / "config/figures/fig4_1.yaml"
    spec.write_text(spec.read_text().replace("caption:", "caption: (edited)", 1))
    planned = _planned(snakemake(work, "-n", "-p", "--rerun-triggers", "mtime"))
    assert {p.split()[1] for p in planned} == {"figure", "report"}, planned
    [figure] = [p for p in planned if p.startswith("sdfdi figure")]
    specs = [w for w in figure.split() if w.startswith("config/figures/")]
    assert "config/figures/fig4_1.yaml" in specs and len(specs) <= 4 and all("fig4_" in w for w in specs), figure


def test_adding_a_scenario_file_adds_its_trace(built, tmp_path):
    work = copy_of(built, tmp_path)
    text = (work / "config/scenarios/ch4/ex4_2.yaml").read_text().replace("id: ex4_2", "id: ex4_2_larger")
    (work / "config/scenarios/ch4/ex4_2_larger.yaml").write_text(text.replace("value: 3}", "value: 6}"))
    planned = _planned(snakemake(work, "-n", "-p"))
    simulate = [s for p in planned if p.startswith("sdfdi simulate") for s in p.split()[2:]]
    assert "config/scenarios/ch4/ex4_2_larger.yaml" in simulate, planned     # with its chapter's batches only
    assert all(s.startswith("config/scenarios/ch4/") for s in simulate), planned
    assert {p.split()[1] for p in planned} <= {"simulate", "figure", "check", "verdicts", "report"}, planned


def test_the_same_scenario_id_twice_is_an_error(built, tmp_path):
    work = copy_of(built, tmp_path)
    shutil.copy2(work / "config/scenarios/ch4/ex4_1.yaml", work / "config/scenarios/ch2/ex4_1.yaml")
    result = snakemake(work, "-n")
    assert result.returncode != 0 and "scenario id 'ex4_1' is also defined by" in result.stdout + result.stderr


def test_benchmark_files_time_every_job(built):
    simulations, figures = batches(built)
    tsv = {p.relative_to(built / "results/benchmarks").as_posix() for p in (built / "results/benchmarks").rglob("*.tsv")}
    assert tsv == {f"simulate/{b}.tsv" for b in simulations} | {f"figures/{b}.tsv" for b in figures} | {
        "checks/report.tsv", "report/report.tsv"}
    header = (built / "results/benchmarks/report/report.tsv").read_text().splitlines()[0].split("\t")
    assert header[0] == "s" and "cpu_time" in header


def _pngs():
    return sorted(p.name for p in (BASELINES / "figures").glob("*.png"))


@pytest.mark.parametrize("name", _pngs())
def test_figure_matches_baseline(built, name, tmp_path_factory):
    from matplotlib.testing.compare import compare_images

    actual = built / "results/figures" / name
    assert actual.exists(), f"{name} was not generated"
    out = tmp_path_factory.mktemp("figure-diff")
    shutil.copy2(actual, out / name)
    failure = compare_images(str(BASELINES / "figures" / name), str(out / name), tol=RMS_TOLERANCE)
    assert failure is None, failure            # the diff image is written next to the copy in the tmp folder


def test_every_generated_figure_has_a_baseline(built):
    generated = sorted(p.name for p in (built / "results/figures").glob("*.png"))
    assert generated == _pngs(), "new or missing figures: regenerate baselines with `sdfdi baselines`"


def _leaves(value, path=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, f"{path}.{k}" if path else k)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _leaves(v, f"{path}[{i}]")
    else:
        yield path, value


@pytest.mark.parametrize("name", sorted(p.name for p in (BASELINES / "derived").glob("*.json")))
def test_derived_quantities_match_stored_values(built, name):
    stored = dict(_leaves(json.loads((BASELINES / "derived" / name).read_text())))
    fresh = dict(_leaves(json.loads((built / "results/derived" / name).read_text())))
    assert sorted(stored) == sorted(fresh), "keys changed: regenerate baselines with `sdfdi baselines`"
    for key, old in stored.items():
        new = fresh[key]
        if isinstance(old, float) and isinstance(new, float):
            assert math.isclose(new, old, rel_tol=1e-7, abs_tol=1e-10), f"{key}: {new} != stored {old}"
        else:
            assert new == old, f"{key}: {new!r} != stored {old!r}"


def test_trace_metadata_identifies_the_scenario(built):
    import sdfdi
    from sdfdi.scenario import load, scenario_hash
    from sdfdi.traceio import trace_metadata

    meta = trace_metadata(built / "results/traces/ex4_1.parquet")
    assert meta["scenario"] == "ex4_1" and meta["version"] == sdfdi.__version__
    assert json.loads(meta["units"])["t"] == "s"
    assert meta["scenario_hash"] == scenario_hash(load(ROOT / "config/scenarios/ch4/ex4_1.yaml"))


def test_traces_are_reproducible(built, tmp_path):
    """The same scenario gives the same decoded trace, run after run."""
    import pandas as pd

    from sdfdi.cli import main

    out = tmp_path / "again.parquet"
    assert main(["simulate", str(ROOT / "config/scenarios/ch4/ex4_4.yaml"), "--trace", str(out),
                 "--derived", str(tmp_path / "again.json")]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(out), pd.read_parquet(built / "results/traces/ex4_4.parquet"))


def test_figures_are_deterministic(built, tmp_path):
    from sdfdi.figures import render
    from sdfdi.project import load_figure_spec

    spec = load_figure_spec(ROOT / "config/figures/fig4_1.yaml")
    for i in (1, 2):
        render(spec, built / "results/traces", built / "results/derived", tmp_path / f"a{i}.png", tmp_path / f"a{i}.pdf")
    assert (tmp_path / "a1.png").read_bytes() == (tmp_path / "a2.png").read_bytes()
    assert (tmp_path / "a1.pdf").read_bytes() == (tmp_path / "a2.pdf").read_bytes()


def test_lint_reports_only_the_software_stack_recommendation(built):
    """`snakemake --lint`: nothing but the conda/container hint (the stack is the pinned pip install)."""
    result = snakemake(built, "--lint")
    lines = [line.strip() for line in (result.stdout + result.stderr).splitlines() if line.strip().startswith("* ")]
    assert lines and all("conda environment or container" in line for line in lines), lines


def test_snakemake_report_lists_every_figure_with_its_caption(built, tmp_path):
    import subprocess
    import sys
    import zipfile

    out = tmp_path / "report.zip"
    result = subprocess.run([sys.executable, "-m", "snakemake", "--report", str(out)], cwd=built,
                            env=pipeline_env(built), capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-3000:]
    text = "".join(zipfile.ZipFile(out).read(n).decode("utf-8", "replace") for n in zipfile.ZipFile(out).namelist()
                   if n.endswith((".html", ".js")))
    for fid, figure in index(built).figures.items():
        assert f"{fid}.png" in text and figure.spec["caption"][:40] in text, fid


def test_small_test_configuration_builds_chapter_4_only(built):
    result = snakemake(built, "-n", "-p", "--configfile", str(ROOT / ".test/config/config.yaml"), "--forceall")
    planned = _planned(result)
    simulated = [p for p in planned if p.startswith("sdfdi simulate")]
    assert simulated and all("/ch4/" in p for p in simulated), planned
