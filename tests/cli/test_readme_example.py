"""The README's examples are what vnav prints today (the first drifted once, unseen; the CSV
and optimisation examples later drifted too, until these tests)."""

from __future__ import annotations

from pathlib import Path

from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
COMMAND = "$ vnav cost flightplans/e190-cyul-cyvr-4.yaml\n"


def _shown(command: str) -> str:
    """What the README shows after `$ command`, up to the end of its code block."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    start = readme.index(f"$ {command}\n") + len(command) + 3
    return readme[start : readme.index("```", start)]


def _run(monkeypatch, args: list[str]) -> str:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    return result.stdout


def test_the_readme_shows_what_vnav_cost_prints(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    shown = _shown(COMMAND[2:-1])
    assert _run(monkeypatch, ["cost", "flightplans/e190-cyul-cyvr-4.yaml"]) == shown


def test_the_readme_csv_example_is_what_vnav_cost_prints(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Its header and row (the example's other lines are the errors of the two bad files)."""
    shown = _shown(
        "vnav cost flightplans/e190-cyul-cyvr-4.yaml bad.yaml missing.yaml --format csv --totals"
    ).splitlines()
    args = ["cost", "flightplans/e190-cyul-cyvr-4.yaml", "--format", "csv", "--totals"]
    assert _run(monkeypatch, args).splitlines() == shown[:2]


def test_the_readme_optimisation_is_what_vnav_optimize_prints(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Every line shown, in order (`...` stands for the lines left out)."""
    command = "vnav optimize flightplans/a333-klax-kmsp-4.yaml --ci 0,1800 --mach 0.78-0.82"
    shown = [line for line in _shown(command).splitlines() if line != "..."]
    printed = iter(_run(monkeypatch, command.split()[1:]).splitlines())
    for line in shown:
        assert any(got == line for got in printed), f"the README shows {line!r}"
