"""`vnav airports QUERY`: airports of airportsdata by code, name or city.

A query that is an airport's ICAO or IATA code finds that airport first; otherwise every word of
the query must begin a word of the airport's name or city (case, accents and punctuation
ignored): airports of the city named first, then those with an IATA code (those of scheduled
flights).
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from typing import Any

from vnav_cli.errors import VnavError

MAX_QUERY_CHARS = 100
_WORD = re.compile(r"\w+")


@dataclass(frozen=True)
class Airport:
    icao: str
    iata: str
    name: str
    city: str
    country: str
    lat_deg: float
    lon_deg: float
    elevation_ft: float


#: Letters that are not a base letter and an accent in Unicode (NFKD leaves them whole), as
#: they are written without their stroke or ligature: `Tromsø` matches `tromso`, `Łódź` `lodz`.
_PLAIN_LETTERS = str.maketrans(
    {"ø": "o", "Ø": "O", "ł": "l", "Ł": "L", "đ": "d", "Đ": "D", "ð": "d", "Ð": "D", "ħ": "h",
     "Ħ": "H", "ı": "i", "æ": "ae", "Æ": "AE", "œ": "oe", "Œ": "OE", "þ": "th", "Þ": "TH"}
)  # fmt: skip


def _folded(text: str) -> str:
    """Text without case or accents: `Zürich` matches `zurich`, `Tromsø` `tromso`."""
    decomposed = unicodedata.normalize("NFKD", text.translate(_PLAIN_LETTERS))
    return "".join(c for c in decomposed if not unicodedata.combining(c)).casefold()


def _words(text: str) -> list[str]:
    """The words of a name, a city or a query, folded: `Paris-Orly` is `paris` and `orly`."""
    return _WORD.findall(_folded(text))


def _airport(entry: dict[str, Any]) -> Airport:
    return Airport(
        icao=str(entry["icao"]),
        iata=str(entry.get("iata") or ""),
        name=str(entry.get("name") or ""),
        city=str(entry.get("city") or ""),
        country=str(entry.get("country") or ""),
        lat_deg=float(entry["lat"]),
        lon_deg=float(entry["lon"]),
        elevation_ft=float(entry.get("elevation") or 0.0),
    )


def search_airports(query: str, limit: int) -> tuple[list[Airport], int]:
    """The airports a query finds (codes first, then name or city matches), at most limit, and
    how many it finds in all."""
    from vnav_cli.route import all_airports

    # (split as names are: a word of the query holding `-`, `.` or `'` matched no name)
    words = _words(query)
    if not words or len(query) > MAX_QUERY_CHARS:
        raise VnavError(
            f"airports: give a code, a name or a city of up to {MAX_QUERY_CHARS} characters, "
            "e.g. LFPG, CDG or 'paris'"
        )
    entries = all_airports()
    code = query.strip().upper()
    exact = [e for e in entries.values() if code in (e["icao"], e.get("iata"))]
    exact.sort(key=lambda e: e["icao"] != code)  # an ICAO match before an IATA one
    seen = {e["icao"] for e in exact}
    matches = []
    for entry in entries.values():
        if entry["icao"] in seen:
            continue
        tokens = _words(f"{entry.get('name', '')} {entry.get('city', '')}")
        if all(any(t.startswith(word) for t in tokens) for word in words):
            matches.append(entry)
    wanted = " ".join(words)
    # the city itself first (`paris`: the airports of Paris), then those with an IATA code
    matches.sort(
        key=lambda e: (" ".join(_words(str(e.get("city") or ""))) != wanted, not e.get("iata"),
                       e["icao"])
    )  # fmt: skip
    found = exact + matches
    return [_airport(e) for e in found[:limit]], len(found)
