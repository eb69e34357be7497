"""`vnav validate` through click's CliRunner."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

pytestmark = pytest.mark.needs_extra("model")

ROOT = Path(__file__).resolve().parents[2]
PLAN = str(ROOT / "flightplans" / "a333-cyul-cyyz-1.yaml")


def run(*args: str) -> tuple[int, str, str]:
    r = CliRunner().invoke(cli, list(args))
    return r.exit_code, r.stdout, r.stderr


def test_csv_contract() -> None:
    code, out, err = run("validate", PLAN, "--format", "csv")
    assert code == 0, err
    lines = out.splitlines()
    assert lines[0] == (
        "plan,phase,fuel_pdb_kg,fuel_ref_kg,fuel_diff_pct,time_pdb_min,time_ref_min,time_diff_pct"
    )
    rows = list(csv.DictReader(io.StringIO(out)))
    assert rows[-1]["phase"] == "total"
    assert rows[0]["phase"] == "climb_ias_250"
    for r in rows:
        pdb, ref = float(r["fuel_pdb_kg"]), float(r["fuel_ref_kg"])
        assert float(r["fuel_diff_pct"]) == pytest.approx((pdb - ref) / ref * 100, abs=2e-3)


def test_table_spacing_and_report(tmp_path: Path) -> None:
    report = tmp_path / "validation.md"
    code, out, err = run("validate", PLAN, "--spacing", "10,25,50", "--report", str(report))
    assert code == 0, err
    assert "faster" in out and "waypoint spacing against accuracy" in out
    assert "diff (%)" in out and "engine (ms)" in out
    text = report.read_text()
    assert text.startswith("# Validation") and "## Totals" in text
    assert "Where the remaining error comes from" in text


@pytest.mark.parametrize("bad", ["abc", "0,25", "10,,25", "1000"])
def test_bad_spacing_is_a_usage_error(bad: str) -> None:
    code, _, err = run("validate", PLAN, "--spacing", bad)
    assert code == 2 and "spacing" in err and "Traceback" not in err


def test_spacing_with_csv_and_no_report_is_refused_not_dropped(tmp_path: Path) -> None:
    """`--format csv --spacing 10,50` wrote the comparison rows and dropped the sweep without a
    word, exit 0 (found by a hostile-input review): the CSV's columns are the comparison's, so
    the sweep goes in the --report; without one, the run is refused before any flight."""
    out = tmp_path / "v.csv"
    code, _, err = run("validate", PLAN, "--format", "csv", "--spacing", "10,50", "-o", str(out))
    assert code == 2 and "--spacing: the spacing sweep is printed in the table format" in err
    assert "give --report FILE too" in err and not out.exists()


def _report_of_named(plan: Path, name: str) -> list[str]:
    """The lines of the --report of the sample plan renamed `name`, written as `plan`."""
    text = Path(PLAN).read_text(encoding="utf-8")
    text = "\n".join(line for line in text.splitlines() if not line.startswith("name:"))
    plan.write_text(text + f"\nname: '{name}'\n", encoding="utf-8")
    report = plan.with_name("v.md")
    code, _, err = run("validate", str(plan), "--report", str(report))
    assert code == 0, err
    return report.read_text(encoding="utf-8").splitlines()


def test_the_report_escapes_a_plans_markup(tmp_path: Path) -> None:
    """A plan named "A|B" split its row of the report's totals table, every value a column to
    the right; `*`, backticks and <b> were read as markup (found by a hostile-input review)."""
    plan = tmp_path / "p`q.yaml"
    lines = _report_of_named(plan, "A|B *c* `d` <b>e</b>")
    header = next(line for line in lines if line.startswith("| flight"))
    row = next(line for line in lines if line.startswith("| A"))
    assert row.count(" | ") == header.count(" | ")  # (no cell more than the header's)
    assert row.startswith(r"| A\|B \*c\* \`d\` \<b\>e\</b\> | A333 ")
    assert r"### A\|B \*c\* \`d\` \<b\>e\</b\>" in lines
    assert any(line.startswith(f"``{plan}``, A333, ") for line in lines)


def test_the_report_escapes_entities_strikethrough_and_a_closing_hash(tmp_path: Path) -> None:
    """'R&amp;D ~~old~~ #' showed as 'R&D', struck-through text and a heading without its '#'
    (found by a review of 65c51cf)."""
    lines = _report_of_named(tmp_path / "v.yaml", "R&amp;D ~~old~~ #")
    assert r"### R\&amp;D \~\~old\~\~ \#" in lines
