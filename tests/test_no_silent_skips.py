"""The suite's own rule: a test skips only through conftest.py, which fails it under CI=1."""

from __future__ import annotations

import re
from pathlib import Path

TESTS = Path(__file__).resolve().parent
# A skip that CI=1 would not turn into a failure: pytest's own, called or as a mark.
BARE_SKIP = re.compile(r"\bimportorskip\s*\(|\bpytest\.skip\s*\(|\.mark\.skip(if)?\b")


def test_every_skip_goes_through_conftest() -> None:
    offenders = [
        f"{path.relative_to(TESTS.parent)}:{number}: {line.strip()}"
        for path in sorted(TESTS.rglob("*.py"))
        if path.name != "conftest.py" and path != Path(__file__).resolve()
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
        if BARE_SKIP.search(line)
    ]
    assert offenders == [], (
        "skip with @pytest.mark.needs_extra(...) or tests.conftest.skip_unless_ci(...), which "
        "fail under CI=1, instead of:\n" + "\n".join(offenders)
    )
