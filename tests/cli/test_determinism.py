"""The same inputs give the same bytes: every output format, in fresh processes, any hash seed."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PLANS = sorted(str(p) for p in (ROOT / "flightplans").glob("*.yaml"))
OUTPUTS = {
    "table": ["--format", "table"],
    "table-segments": ["--format", "table", "--segments"],
    "csv": ["--format", "csv"],
    "csv-segments": ["--format", "csv", "--segments"],
    "json": ["--format", "json"],
    "json-segments": ["--format", "json", "--segments"],
    "geojson": ["--format", "geojson"],
}
# One process per run writes every output, so that two runs cost two process starts, not 14.
DRIVER = """
import contextlib, io, json, sys
from vnav_cli.cli.main import cli

outputs, plans = json.loads(sys.argv[1]), sys.argv[2:]
for name, args in outputs.items():
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        cli.main(["cost", *plans, *args, "-o", name], standalone_mode=False)
    with open(f"{name}.stderr", "w", encoding="utf-8") as stream:
        stream.write(err.getvalue())
cli.main(["check", *plans, "--baseline", "baseline.yaml", "--update"], standalone_mode=False)
"""


def _run(out: Path, seed: str) -> subprocess.Popen[bytes]:
    out.mkdir()
    # Each run in its own folder, named alike from inside: nothing but the seed differs.
    path = os.pathsep.join(p for p in (str(ROOT), os.environ.get("PYTHONPATH")) if p)
    env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": path}
    args = [sys.executable, "-c", DRIVER, json.dumps(OUTPUTS), *PLANS]
    return subprocess.Popen(args, cwd=out, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def test_two_runs_with_different_hash_seeds_write_identical_bytes(tmp_path: Path) -> None:
    runs = {seed: _run(tmp_path / f"seed-{seed}", seed) for seed in ("1", "4242")}
    results = {seed: p.communicate(timeout=120) for seed, p in runs.items()}
    for seed, p in runs.items():
        assert p.returncode == 0, results[seed][1].decode()
    assert results["1"][0] == results["4242"][0]  # what check --update printed
    first, second = tmp_path / "seed-1", tmp_path / "seed-4242"
    names = sorted(p.name for p in first.iterdir())
    assert names == sorted(p.name for p in second.iterdir())
    assert len(names) == 2 * len(OUTPUTS) + 1
    for name in names:
        a, b = (first / name).read_bytes(), (second / name).read_bytes()
        assert a == b, f"{name} differs between two runs"
        assert name.endswith(".stderr") or len(a) > 1000, name
