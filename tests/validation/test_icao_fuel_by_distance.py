"""vnav's trip fuel (brake release to touchdown) against ICAO's fuel-by-distance table.

ICAO's table (Carbon Emissions Calculator Methodology, Appendix C; the rows in
vnav_cli/report/icao_comparison.py, ICAO_FUEL_BY_DISTANCE_KG, with their source) is a fleet
average from CORINAIR's figures, landing and take-off cycle included, at no stated weight: a
check of order of magnitude and of slope, not a reference to match. The bands hold what
docs/validation.md shows (0.73-0.97 today) with a margin:

- vnav / ICAO within 0.70-1.05 at 500, 1,000 and 2,000 nm. vnav's trip has no taxi and a
  smaller fixed part than ICAO's table (about 350 kg below 2,000 ft for an A320 against about
  1,900 kg that ICAO's figures carry whatever the distance), so it is below ICAO's at short
  range and close at long range; above 1.05 or below 0.70 something moved that the discussion
  in docs/validation.md no longer explains.
- the marginal fuel from 1,000 to 2,000 nm (cruise-dominated) within 0.95-1.25 of ICAO's
  (1.07 for the A320, 1.14 for the E190 today): a per-nm burn 25 % above or 5 % below a fleet
  average of older variants would be a model or table error.
"""

from __future__ import annotations

import functools

import pytest

from vnav_cli.report.icao_comparison import (
    ICAO_COMPARISON,
    ICAO_DISTANCES_NM,
    icao_fuel_kg,
    lto_trip_fuel_kg,
)


@functools.cache
def _trip_kg(aircraft: str, seats: int, distance_nm: float) -> float:
    return lto_trip_fuel_kg(aircraft, seats, distance_nm)[0]


@pytest.mark.parametrize("aircraft,seats", ICAO_COMPARISON)
@pytest.mark.parametrize("distance_nm", ICAO_DISTANCES_NM)
def test_trip_fuel_within_the_band_of_icao(aircraft: str, seats: int, distance_nm: float) -> None:
    ratio = _trip_kg(aircraft, seats, distance_nm) / icao_fuel_kg(aircraft, distance_nm)
    assert 0.70 <= ratio <= 1.05, ratio


@pytest.mark.parametrize("aircraft,seats", ICAO_COMPARISON)
def test_marginal_fuel_within_the_band_of_icao(aircraft: str, seats: int) -> None:
    vnav = _trip_kg(aircraft, seats, 2000.0) - _trip_kg(aircraft, seats, 1000.0)
    icao = icao_fuel_kg(aircraft, 2000.0) - icao_fuel_kg(aircraft, 1000.0)
    assert 0.95 <= vnav / icao <= 1.25, vnav / icao


def test_icao_table_is_read_at_its_own_distances_and_between() -> None:
    assert icao_fuel_kg("A320", 1000.0) == 7772.0
    assert icao_fuel_kg("E190", 2000.0) == 9913.0
    assert icao_fuel_kg("A320", 1250.0) == pytest.approx((7772.0 + 10766.0) / 2)
    with pytest.raises(ValueError):
        icao_fuel_kg("E190", 2500.0)


def test_the_discussions_figures_are_the_tables() -> None:
    """The discussion under the table is worked out from the table's own figures (it once held
    figures written by hand that the table had left behind: 6.23 kg/nm where it gave 6.28)."""
    from vnav_cli.report.icao_comparison import _lto_discussion

    figures = {  # (trip, take-off, approach, ICAO) at 500, 1,000 and 2,000 nm
        "A320": {500.0: (3400.0, 200.0, 100.0, 4585.0), 1000.0: (6500.0, 220.0, 100.0, 7772.0),
                 2000.0: (12800.0, 240.0, 100.0, 13648.0)},
        "E190": {500.0: (2600.0, 150.0, 80.0, 3567.0), 1000.0: (4850.0, 160.0, 80.0, 5778.0),
                 2000.0: (9600.0, 180.0, 80.0, 9913.0)},
    }  # fmt: skip
    text = " ".join(_lto_discussion(figures).split())
    # 3400/4585 = 0.742, 2600/3567 = 0.729; 12800/13648 = 0.938, 9600/9913 = 0.968
    assert "73-74 % at 500 nm, 84 % at 1,000 nm and 94-97 % at 2,000 nm" in text
    # A320: 6,300 kg over 1,000 nm against ICAO's 5,876: 7 % above; fixed parts 200 and 100 kg
    assert "7 % above for the A320 (6.300 against 5.876 kg/nm)" in text
    assert "15 % above for the E190 (4.750 against 4.135 kg/nm)" in text
    assert (
        "about 1,900 kg (A320) and 1,640 kg (E190)" in text
        and "vnav's about 200 and 100 kg" in text
    )
    assert "together, 230-340 kg" in text
