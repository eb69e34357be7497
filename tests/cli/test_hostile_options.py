"""Hostile command-line options: numbers in forms plans refuse (nan, inf, 1_000), options given
twice, options that another option makes meaningless. Each is bad usage: exit status 2, the
option named, no traceback, and no work done."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
BASELINE = ROOT / "flightplans" / "baseline.yml"


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def assert_usage_error(code: int, out: str, err: str, option: str, reason: str) -> None:
    assert code == 2, (code, out, err)
    assert "Traceback" not in err
    assert out == ""
    error = [line for line in err.splitlines() if line.startswith("Error:")]
    assert len(error) == 1, err
    assert option in error[0] and reason in error[0], error[0]


NOT_DECIMAL = "is not a finite number in plain decimal"


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("optimize", PLAN, "--min-step-nm", "nan"), "--min-step-nm"),  # was a traceback
        (("optimize", PLAN, "--mach-step", "nan"), "--mach-step"),  # was a traceback
        (("optimize", PLAN, "--step-every-nm", "nan"), "--step-every-nm"),  # was exit 0
        (("optimize", PLAN, "--min-step-nm", "1_0"), "--min-step-nm"),
        (("optimize", PLAN, "--ci", "1_000"), "--ci"),  # was read as 1000
        (("optimize", PLAN, "--ci", "0,nan"), "--ci"),
        (("batch", "routes.csv", "--optimize", "--ci", "0x10"), "--ci"),
        (("check", PLAN, "--baseline", BASELINE, "--rtol", "nan"), "--rtol"),  # passed all
        (("check", PLAN, "--baseline", BASELINE, "--rtol", "1_0"), "--rtol"),
        (("validate", PLAN, "--step", "nan"), "--step"),  # was an atmosphere error
        (("validate", PLAN, "--spacing", "1_0,25"), "--spacing"),
    ],
)
def test_a_number_option_takes_plain_decimal_finite_numbers(
    args: tuple[object, ...], option: str
) -> None:
    code, out, err = run(*args)
    assert_usage_error(code, out, err, option, "plain decimal")


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("cost", PLAN, "--format", "json", "--format", "csv"), "--format is given twice"),
        (("cost", PLAN, "-f", "json", "--format", "csv"), "--format is given twice"),
        (("cost", PLAN, "--aircraft", "A320", "--aircraft", "E190"), "--aircraft is given twice"),
        (("validate", PLAN, "--progress", "--no-progress"), "--no-progress is given twice"),
        (("pdb", "list", "-f", "tsv", "-f", "table"), "--format is given twice"),
        (("check", PLAN, "--baseline", BASELINE, "--rtol", "1", "--rtol", "5"), "--rtol is"),
    ],
)
def test_an_option_given_twice_is_refused_not_read_as_its_last_copy(
    args: tuple[object, ...], option: str
) -> None:
    code, out, err = run(*args)
    assert_usage_error(code, out, err, option, "give it once")


@pytest.mark.parametrize(
    ("args", "where"),
    [
        (
            ("cost", PLAN, "--set", "cruise_mach=0.7", "--set", "cruise_mach=0.8"),
            "--set cruise_mach=0.8: cruise_mach: given twice (first by --set cruise_mach=0.7)",
        ),
        (
            ("cost", PLAN, "--weight-kg", "40000", "--set", "weight_kg=41000"),
            "--set weight_kg=41000: weight_kg: given twice (first by --weight-kg 40000)",
        ),
        (
            ("cost", "LFPG", "LIRF", "--aircraft", "A320", "--weight-kg", "60000", "--set",
             "origin=EGLL"),
            "--set origin=EGLL: origin: given twice (first by ORIGIN LFPG)",
        ),
        (
            ("optimize", PLAN, "--aircraft", "A320", "--set", "aircraft=E190"),
            "--set aircraft=E190: aircraft: given twice (first by --aircraft A320)",
        ),
    ],
)  # fmt: skip
def test_a_plan_key_given_twice_on_the_command_line_is_refused(
    args: tuple[object, ...], where: str
) -> None:
    code, out, err = run(*args)
    assert (code, out) == (2, ""), err
    assert err.splitlines() == [f"Error: {where}; give each plan key once"]


@pytest.mark.parametrize(
    "extra",
    [("--aircraft", "A320"), ("-o", "pdbs/A320"), ("--model", "bada3"), ("--all",)],
)
def test_pdb_build_list_refuses_the_options_it_would_ignore(
    extra: tuple[str, ...], tmp_path: Path
) -> None:
    code, out, err = run("pdb", "build", "--list", *extra)
    assert_usage_error(code, out, err, extra[0].lstrip("-")[:3], "--list lists the buildable")
    assert not (Path.cwd() / "pdbs").exists()


def test_batch_names_a_search_option_as_the_user_wrote_it(tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n")
    code, out, err = run("batch", routes, "--mach", "0.7-0.8")
    assert_usage_error(code, out, err, "--mach is an option of --optimize", "")


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("cost", PLAN, "-o", "{missing}/out.csv"), "-o"),
        (("cost", PLAN, "-o", "{file}/out.csv"), "-o"),
        (("batch", "{routes}", "-o", "{missing}/out.csv"), "-o"),
        (("optimize", PLAN, "--steps", "none", "-o", "{missing}/best.yaml"), "-o"),
        (("validate", PLAN, "--report", "{missing}/validation.md"), "--report"),
        (("validate", PLAN, "-o", "{missing}/validation.csv"), "-o"),
        (("check", PLAN, "--baseline", "{missing}/baseline.yml", "--update"), "--baseline"),
        (("check", PLAN, "--baseline", BASELINE, "-o", "{missing}/report.txt"), "-o"),
        (("schema", "plan", "-o", "{missing}/plan.schema.json"), "-o"),
        (("plot", PLAN, "-o", "{missing}/flight.png"), "-o"),
    ],
)
def test_an_output_in_a_folder_that_does_not_exist_is_refused_before_the_work(
    tmp_path: Path, args: tuple[object, ...], option: str
) -> None:
    """It was found only when written, after the work (exit 1): a costing, a whole batch or an
    optimisation thrown away."""
    (tmp_path / "file").write_text("x\n", encoding="utf-8")
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    names = {"missing": tmp_path / "missing", "file": tmp_path / "file", "routes": routes}
    code, out, err = run(*(str(a).format(**names) for a in args))
    assert_usage_error(code, out, err, option, "file elsewhere")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "routes.csv"]


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("batch", "{routes}", "--jobs", "1_0"), "--jobs"),  # was read as 10
        (("batch", "{routes}", "--jobs", "\u0662"), "--jobs"),  # an Arabic-Indic 2, was 2
        (("pdb", "build", "--aircraft", "E190", "-o", "{out}", "--jobs", "0_2"), "--jobs"),
        (("airports", "paris", "--limit", "0_1"), "--limit"),  # was read as 1
    ],
)
def test_a_whole_number_option_takes_plain_decimal_digits(
    tmp_path: Path, args: tuple[object, ...], option: str
) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    names = {"routes": routes, "out": tmp_path / "E190"}
    code, out, err = run(*(str(a).format(**names) for a in args))
    assert_usage_error(code, out, err, option, "whole number in plain decimal")


@pytest.mark.parametrize(
    "args",
    [
        ("batch", "{routes}", "--jobs", "100000", "-o", "{out}"),
        ("batch", "{routes}", "--jobs", "257", "-o", "{out}"),
        ("pdb", "build", "--aircraft", "E190", "-o", "{out}", "--jobs", "100000"),
    ],
)
def test_jobs_is_bounded_so_that_a_typo_does_not_start_100000_processes(
    tmp_path: Path, args: tuple[object, ...]
) -> None:
    """`vnav batch routes.csv --jobs 100000` forked processes until the machine stopped."""
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    names = {"routes": routes, "out": tmp_path / "out"}
    code, out, err = run(*(str(a).format(**names) for a in args))
    assert_usage_error(code, out, err, "--jobs", "1<=x<=256")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["routes.csv"]


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("cost", "{plan}", "-o", "{pdb}/aircraft.yaml"), "-o"),  # was written over
        (("cost", "{plan}", "-o", "{pdb}/totals.csv"), "-o"),  # made the PDB invalid
        (("batch", "{routes}", "-o", "{pdb}/climb_ias.csv.gz"), "-o"),
        (("optimize", "{plan}", "--steps", "none", "-o", "{pdb}/aircraft.yaml"), "-o"),
        (("validate", "{plan}", "--report", "{pdb}/validation.md"), "--report"),
        (("validate", "{plan}", "-o", "{pdb}/validation.csv"), "-o"),
        (("check", "{plan}", "--baseline", BASELINE, "-o", "{pdb}/report.json"), "-o"),
        (("schema", "plan", "-o", "{pdb}/plan.schema.json"), "-o"),
        (("plot", "{plan}", "-o", "{pdb}/flight.png"), "-o"),
    ],
)
def test_an_output_in_a_pdb_folder_is_refused_before_the_work(
    tmp_path: Path, args: tuple[object, ...], option: str
) -> None:
    """`vnav cost plan.yaml -o pdbs/E190/aircraft.yaml` wrote the costing over the PDB the plan
    flies, and any other file written in a PDB folder makes `vnav pdb check` and every later
    costing refuse the PDB: a PDB folder is written by `vnav pdb build` only."""
    import shutil

    pdb = tmp_path / "pdbs" / "E190"
    shutil.copytree(ROOT / "pdb" / "E190", pdb)
    before = {p.name: p.read_bytes() for p in pdb.iterdir()}
    plan = tmp_path / "plan.yaml"
    plan.write_text("aircraft: pdbs/E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n")
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,pdbs/E190,45000\n")
    names = {"plan": plan, "routes": routes, "pdb": pdb}
    code, out, err = run(*(str(a).format(**names) for a in args))
    assert_usage_error(code, out, err, option, "is a PDB folder")
    assert {p.name: p.read_bytes() for p in pdb.iterdir()} == before


@pytest.mark.needs_extra("weather")
@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("cost", "{plan}", "-o", "{field}"), "-o"),  # was written over the field, exit 0
        (("optimize", "{plan}", "--steps", "none", "-o", "{field}"), "-o"),
        (("plot", "{plan}", "-o", "{field}", "--format", "png"), "-o"),
        (("batch", "{routes}", "-t", "{plan}", "-o", "{field}"), "-o"),
        (("batch", "{weather_routes}", "-o", "{field}"), "-o"),
    ],
)
def test_an_output_that_is_the_weather_field_a_plan_names_is_refused(
    tmp_path: Path, args: tuple[object, ...], option: str
) -> None:
    """`vnav cost plan.yaml -o era5.nc`, the plan flying era5.nc, wrote the costing over the
    field (exit 0): the field is an input, as the plan is, though no command line names it."""
    import shutil

    field = tmp_path / "era5.nc"
    shutil.copy(ROOT / "flightplans" / "weather" / "jet-2026-12-15-era5-layout.nc", field)
    before = field.read_bytes()
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
        "weather: era5.nc\ndeparture_time: 2026-12-15T10:00:00Z\n"
    )
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination\nCYUL,CYVR\n")
    weather_routes = tmp_path / "weather-routes.csv"
    weather_routes.write_text(
        "origin,destination,aircraft,weight_kg,weather,departure_time\n"
        "CYUL,CYVR,E190,45000,era5.nc,2026-12-15T10:00:00Z\n"
    )
    names = {"plan": plan, "field": field, "routes": routes, "weather_routes": weather_routes}
    code, _, err = run(
        *(str(a).format(**names) for a in args), *(["-q", "-j", "1"] if args[0] == "batch" else [])
    )
    assert code == 2 and "Traceback" not in err, err
    (line,) = err.splitlines()[-1:]
    assert line.startswith(f"Error: {field}: the output") and "is also an input" in line, err
    assert field.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "era5.nc",
        "plan.yaml",
        "routes.csv",
        "weather-routes.csv",
    ]


@pytest.mark.parametrize(
    ("args", "reason"),
    [
        (("-o", "{tmp}/profile.pdf"), "vnav plot writes png or svg, not .pdf"),  # was a PNG
        (("-o", "{tmp}/profile.jpg"), "vnav plot writes png or svg, not .jpg"),
        (("-o", "{tmp}/profile.png", "--format", "svg"), "--format svg, but"),  # was an SVG
        (("-o", "{tmp}/profile.SVG", "-f", "png"), "--format png, but"),
    ],
)
def test_plot_writes_the_format_its_file_is_named_for(
    tmp_path: Path, args: tuple[str, ...], reason: str
) -> None:
    """`vnav plot plan.yaml -o profile.pdf` wrote a PNG named profile.pdf, and
    `--format svg -o profile.png` an SVG named .png: the picture was not what its name says."""
    code, out, err = run("plot", PLAN, *(a.format(tmp=tmp_path) for a in args))
    assert_usage_error(code, out, err, "-o", reason)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("optimize", PLAN, "--ci", "0,30,0"), "--ci"),  # was the same optimum twice
        (("optimize", PLAN, "--ci", "30,30.0"), "--ci"),
        (("batch", "routes.csv", "--optimize", "--ci", "1800,1800"), "--ci"),
        (("validate", PLAN, "--spacing", "25,25"), "--spacing"),  # was the same row twice
    ],
)
def test_a_value_given_twice_in_a_list_option_is_refused(
    args: tuple[object, ...], option: str
) -> None:
    code, out, err = run(*args)
    assert_usage_error(code, out, err, option, "is given twice; give each once")


def test_minus_zero_on_the_command_line_is_zero(tmp_path: Path) -> None:
    """`vnav optimize plan --ci -0` printed 'CI -0 kg/h', wrote 'at cost index -0 kg/h' into
    the best plan and -0.0 into its CSV: -0 is 0 on the command line as in a plan."""
    best = tmp_path / "best.yaml"
    args = ("optimize", PLAN, "--ci", "-0", "--altitudes", "FL350", "--mach", "0.78")
    code, out, err = run(*args, "-o", best)
    assert code == 0, err
    assert "CI 0 kg/h" in out and "-0" not in out
    assert "cost index 0 kg/h" in best.read_text()
    code, out, err = run(*args, "-f", "csv")
    assert code == 0, err
    assert ",E190,0.0,35000," in out and "-0.0" not in out


@pytest.mark.parametrize(
    "args",
    [
        ("cost", PLAN, "-o", ""),  # was '.: cannot write: Device or resource busy', status 1
        ("optimize", PLAN, "--altitudes", "FL350", "--mach", "0.78", "-o", ""),  # after the work
        ("batch", "{routes}", "-o", ""),  # was a traceback
        ("batch", ""),
        ("check", PLAN, "--baseline", ""),  # was '.: the file name must end in .yaml, ...'
        ("validate", PLAN, "--report", ""),  # after the work
        ("plot", PLAN, "-o", ""),
        ("schema", "plan", "-o", ""),
        ("pdb", "check", ""),  # checked the current folder
        ("pdb", "build", "E190", "-o", ""),
        ("cost", ""),  # was ': a folder, not a flight plan file'
        ("check", "", "--baseline", BASELINE),
    ],
)
def test_an_empty_file_name_is_refused_not_read_as_the_current_folder(
    tmp_path: Path, args: tuple[object, ...]
) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n")
    code, out, err = run(*(str(a).format(routes=routes) for a in args))
    assert_usage_error(code, out, err, "", "an empty file name; give a")
    assert list(tmp_path.iterdir()) == [routes]


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("cost", PLAN, "-o", "{out}/"), "-o"),
        (("batch", "{routes}", "-o", "{out}/"), "-o"),  # wrote a file named out
        (("optimize", PLAN, "--steps", "none", "-o", "{out}/"), "-o"),
        (("validate", PLAN, "--report", "{out}/"), "--report"),
        (("check", PLAN, "--baseline", BASELINE, "-f", "json", "-o", "{out}/"), "-o"),
        (("schema", "plan", "-o", "{out}/"), "-o"),
        (("plot", PLAN, "-o", "{out}/"), "-o"),
        (("cost", "{routes}/"), ""),  # read routes.csv as a plan
    ],
)
def test_a_file_name_ending_in_a_slash_is_refused_not_read_without_it(
    tmp_path: Path, args: tuple[object, ...], option: str
) -> None:
    """Path("out/") is Path("out"): `-o out/`, meant as a folder, wrote a file named out."""
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    names = {"out": tmp_path / "out", "routes": routes}
    code, out, err = run(*(str(a).format(**names) for a in args))
    assert_usage_error(code, out, err, option, "ends in a slash, which names a folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["routes.csv"]


@pytest.mark.parametrize(
    ("alias", "there"),
    [(a, t) for a in ("relative", "dotdot", "symlink") for t in (False, True)]
    + [("hardlink", True)],  # (a hard link is to a file that is there)
    ids=lambda v: {False: "new", True: "existing"}.get(v, v),
)
def test_validate_refuses_one_file_for_both_outputs(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, alias: str, there: bool
) -> None:
    """--report F -o F wrote the table, then the report over it: one output silently lost; so
    did any other name of F (./F from F's folder, sub/../F, a symbolic or a hard link to F)."""
    monkeypatch.chdir(tmp_path)
    target = tmp_path / "v.md"
    if there:
        target.write_text("an earlier run's report\n")
    (tmp_path / "sub").mkdir()
    other: str | Path = target
    if alias == "relative":
        other = "./v.md"  # (a string: pathlib would drop the ./)
    elif alias == "dotdot":
        other = "sub/../v.md"
    elif alias == "symlink":
        other = tmp_path / "sub" / "link.md"
        other.symlink_to(target)
    elif alias == "hardlink":
        other = tmp_path / "sub" / "hard.md"
        os.link(target, other)
    assert str(other) != str(target)
    code, out, err = run("validate", PLAN, "--report", target, "-o", other)
    assert_usage_error(code, out, err, "--report and -o", "the same file")
    if there:
        assert target.read_text() == "an earlier run's report\n"
    else:
        assert not target.exists()


def test_cost_leaves_its_output_alone_when_no_plan_could_be_costed(tmp_path: Path) -> None:
    """Every plan failing wrote an empty table over the output of an earlier run."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("aircraft: E190\n")
    target = tmp_path / "k.txt"
    target.write_text("an earlier run's results\n")
    result = CliRunner().invoke(cli, ["cost", str(bad), str(bad), "-o", str(target)])
    assert result.exit_code == 2, result.stderr
    assert "2 of 2 plans could not be costed; " in result.stderr
    assert "Traceback" not in result.stderr
    assert target.read_text() == "an earlier run's results\n"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--bogus"], "Error: No such option '--bogus'. (see 'vnav --help')"),
        (["bogus"], "Error: No such command 'bogus'. (see 'vnav --help')"),
        (["pdb", "bogus"], "Error: No such command 'bogus'. (see 'vnav pdb --help')"),
        (["pdb", "info"], "Error: Missing argument 'NAME'. (see 'vnav pdb info --help')"),
        (
            ["cost", "-o", "/tmp"],
            "Error: Invalid value for '-o' / '--output': File '/tmp' is a directory. "
            "(see 'vnav cost --help')",
        ),
        (
            ["airports", "-n", "0", "x"],
            "Error: Invalid value for '-n' / '--limit': 0 is not in the range x>=1. "
            "(see 'vnav airports --help')",
        ),
    ],
)
def test_a_usage_error_is_one_line(args: list[str], message: str) -> None:
    """Found by a hostile-input review: click printed the usage, a hint and a blank line before
    an option's error, four lines where every other error takes one."""
    invoked = CliRunner().invoke(cli, args, prog_name="vnav")
    assert invoked.exit_code == 2 and invoked.stderr == message + "\n"
    command = [sys.executable, "-m", "vnav_cli", *args]
    run = subprocess.run(command, capture_output=True, text=True, check=False)
    assert run.returncode == 2 and run.stderr == message + "\n"


def test_a_group_without_its_command_prints_its_help_as_it_is() -> None:
    """`vnav pdb` prints its help (exit 2, as click has it): the one-line rule for errors had
    made it one line of escaped line breaks."""
    result = CliRunner().invoke(cli, ["pdb"], prog_name="vnav")
    assert result.exit_code == 2
    assert "\\n" not in result.output
    assert result.output.startswith("Usage: vnav pdb [OPTIONS] COMMAND [ARGS]...\n")


@pytest.mark.parametrize(
    "args",
    [
        ["check", "p.yaml", "--baseline", "b.yml", "--rtol", "1e-400"],
        ["optimize", "p.yaml", "--ci", "0,1e-400"],
        ["validate", "p.yaml", "--spacing", "5,1e-400"],
        ["cost", "CYUL", "CYVR", "--aircraft", "E190", "--weight-kg", "45000", "--set",
         "isa_dev_c=1e-400"],
    ],
)  # fmt: skip
def test_a_number_too_small_to_hold_on_the_command_line_says_so(args: list[str]) -> None:
    """A review found `--rtol 1e-400` called 'not a number in plain decimal'."""
    result = CliRunner().invoke(cli, args, prog_name="vnav")
    assert result.exit_code == 2 and len(result.stderr.splitlines()) == 1, result.stderr
    assert "'1e-400' is smaller than any number vnav can hold" in result.stderr


@pytest.mark.parametrize(
    "args",
    [
        ["cost", "A" * 5000],
        ["cost", "A" * 5000, "LIRF", "--aircraft", "A320", "--weight-kg", "60000"],
        ["pdb", "check", "A" * 5000],
    ],
)
def test_a_name_too_long_to_look_up_is_a_one_line_error(args: list[str]) -> None:
    """A review found a traceback for a 5,000-character plan or PDB name (the system's 'File
    name too long' raised by the check of whether it exists)."""
    result = CliRunner().invoke(cli, args, prog_name="vnav")
    assert result.exit_code == 2 and "Traceback" not in result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert len(result.stderr.splitlines()) <= 2 and result.stderr.startswith(("Error: ", "A"))
