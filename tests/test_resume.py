"""Faults: a build killed mid-way (SIGKILL to its process group) resumes with only the missing jobs.

After SIGKILL Snakemake keeps its lock (`snakemake --unlock` releases it) and marks the killed job's
outputs incomplete; the default profile's `rerun-incomplete: true` makes a plain rerun redo that job
with the ones never started, and nothing that had finished. Every output of the resumed build opens.
"""
from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT
from tests.conftest import batches as project_batches
from tests.test_bad_input import SCENARIOS, make_project, smk

pytestmark = pytest.mark.slow
EXTRA = ("ex4_2_perturbed", "ex4_3", "ex4_6")          # beside make_project's ex4_1 and ex4_2


def _planned(dry_run: str) -> dict[str, int]:
    """Job stats of a `snakemake -n` output: rule -> count."""
    table = dry_run.split("Job stats:", 1)[1]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m.group(1) != "total"}


def _incomplete(root: Path) -> set[str]:
    import base64

    folder = root / ".snakemake" / "incomplete"
    return {base64.b64decode(p.name).decode() for p in folder.iterdir()} if folder.is_dir() else set()


def _opens(path: Path) -> None:
    """Read an output the way its consumer does."""
    if path.suffix == ".parquet":
        from sdfdi.traceio import read_trace

        assert read_trace(path)["run"].size > 0
    elif path.suffix == ".json":
        json.loads(path.read_text())
    elif path.suffix == ".png":
        import matplotlib.image

        assert matplotlib.image.imread(path).size > 0
    elif path.suffix == ".csv":
        import csv

        assert list(csv.DictReader(path.open()))
    elif path.suffix in (".md", ".html", ".txt"):
        assert path.read_text().strip()


def _simulated(root: Path, scenarios) -> list[str]:
    """Scenarios whose simulation job has finished: outputs written and not marked incomplete."""
    incomplete = _incomplete(root)
    outputs = {s: [f"results/traces/{s}.parquet", f"results/derived/{s}.json"] for s in scenarios}
    return [s for s, files in outputs.items()
            if all((root / f).exists() and f not in incomplete for f in files)]


def test_killed_build_resumes_with_only_the_missing_jobs(tmp_path):
    (tmp_path / "p").mkdir()
    root = make_project(tmp_path / "p", workflow=True)
    with (root / "config/config.yaml").open("a") as f:
        f.write("batch: {scenarios: 2}\n")                # three simulation jobs, two of two scenarios
    for sid in EXTRA:
        data = yaml.safe_load((ROOT / f"config/scenarios/ch4/{sid}.yaml").read_text())
        data["thesis"].pop("figures", None)                 # figures this small project does not have
        (root / f"config/scenarios/ch4/{sid}.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    scenarios = (*SCENARIOS, *EXTRA)
    batches = {f"simulate_{name}": ids for name, ids in project_batches(root)[0].items()}
    assert len(batches) == 3 and max(map(len, batches.values())) == 2, batches
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONPATH=str(root / "src"))
    full = _planned(smk(root, "-n").stdout)
    build = subprocess.Popen([sys.executable, "-m", "snakemake", "--cores", "1"], cwd=root, env=env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    start = time.monotonic()
    while not _simulated(root, scenarios) and build.poll() is None and time.monotonic() - start < 120:
        time.sleep(0.01)
    assert build.poll() is None, "the build ended before it could be killed"
    os.killpg(build.pid, signal.SIGKILL)                    # the whole process group: snakemake and its job
    build.wait()

    incomplete = _incomplete(root)
    done = {p: p.stat().st_mtime_ns for p in (root / "results").rglob("*")
            if p.is_file() and p.relative_to(root).as_posix() not in incomplete
            and "logs" not in p.parts and "benchmarks" not in p.parts}
    finished = [rule for rule, ids in batches.items() if set(ids) <= set(_simulated(root, scenarios))]
    assert finished, "no simulation job had finished when the build was killed"

    resumed = smk(root, "-n")                             # the dry run plans the missing and incomplete jobs only
    planned = _planned(resumed.stdout)
    assert {r for r in planned if r.startswith("simulate")} == set(batches) - set(finished), resumed.stdout[-2000:]
    assert {k: v for k, v in planned.items() if not k.startswith("simulate")} == \
        {k: v for k, v in full.items() if not k.startswith("simulate")}

    locked = smk(root)                                    # SIGKILL left the lock: Snakemake says how to release it
    assert locked.returncode != 0 and "--unlock" in locked.stdout + locked.stderr
    assert smk(root, "--unlock").returncode == 0
    result = smk(root, cores=False)                       # the default profile: cores, rerun-incomplete
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    rerun = [rule for rule, ids in batches.items() if f"Simulating scenarios {', '.join(ids)}" in result.stdout + result.stderr]
    assert rerun == [rule for rule in batches if rule not in finished], rerun

    for path, mtime in done.items():                      # nothing that had finished was redone
        assert path.stat().st_mtime_ns == mtime, path
    outputs = [p for p in (root / "results").rglob("*") if p.is_file() and "logs" not in p.parts
               and "benchmarks" not in p.parts and not p.name.startswith(".")]
    assert len(outputs) >= 10
    for path in outputs:
        _opens(path)
    assert not _incomplete(root)
    assert "Nothing to be done" in (lambda r: r.stdout + r.stderr)(smk(root, "-n"))
