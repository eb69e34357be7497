"""docs/batch.md's two examples are what `vnav batch` writes today (they had drifted twice,
unseen: a column added, figures of earlier engines, the columns a `cut` picked)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "batch.md").read_text(encoding="utf-8")


def _after(command: str) -> str:
    """The lines the doc shows after `$ command`, up to the next `$ ` or the block's end."""
    start = DOC.index(f"$ {command}\n") + len(command) + 3
    end = min(i for i in (DOC.find("\n$ ", start), DOC.index("\n```", start)) if i >= 0)
    return DOC[start : end + 1]


def _vnav(folder: Path, *args: str) -> None:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    subprocess.run([sys.executable, "-m", "vnav_cli", *args], cwd=folder, env=env, check=False)


def test_the_batch_example_writes_the_results_shown(tmp_path: Path) -> None:
    (tmp_path / "routes.csv").write_text(_after("cat routes.csv"), encoding="utf-8")
    shutil.copy(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml", tmp_path / "plan.yaml")
    _vnav(tmp_path, "batch", "routes.csv", "--template", "plan.yaml", "-o", "results.csv", "-q")
    got = (tmp_path / "results.csv").read_text(encoding="utf-8")
    assert got == _after("cat results.csv")


def test_the_fuel_plan_example_cuts_the_columns_shown(tmp_path: Path) -> None:
    (tmp_path / "fuel.csv").write_text(_after("cat fuel.csv"), encoding="utf-8")
    _vnav(tmp_path, "batch", "fuel.csv", "-o", "fuel-results.csv", "-q")
    command = (
        "vnav batch fuel.csv -o fuel-results.csv -q && cut -d, -f1-4,35,36,38 fuel-results.csv"
    )
    shown = _after(command).splitlines()
    rows = (tmp_path / "fuel-results.csv").read_text(encoding="utf-8").splitlines()
    cut = [
        ",".join(c for k, c in enumerate(r.split(","), 1) if k <= 4 or k in (35, 36, 38))
        for r in rows
    ]
    assert cut == shown
    assert shown[0] == "row,name,origin,destination,block_fuel_kg,block_co2_kg,tow_kg"
