"""Cruise waypoint by waypoint at Cruise Mach, with step climbs at Climb Mach.

method.md section 5 steps 6-7. The en-route part from the TOC is generated lazily and kept, so
that the top-of-descent iteration can cut it at any distance without recomputing it.
"""

from __future__ import annotations

from dataclasses import dataclass

from vnav_cli import atmosphere as atm
from vnav_cli.engine.context import (
    FlightContext,
    State,
    check_weight,
    speed_label,
    walk_bands,
)
from vnav_cli.engine.result import Segment


@dataclass(frozen=True, slots=True)
class _Piece:
    """A generated en-route segment and the step climb it belongs to (-1 for cruise)."""

    segment: Segment
    step_index: int


class Enroute:
    """The cruise and step climbs after the TOC, extended on demand and cut at any TOD."""

    def __init__(self, ctx: FlightContext, toc: State, route_length_nm: float) -> None:
        self._ctx = ctx
        self._pieces: list[_Piece] = []
        self._state = toc
        self._route_length_nm = route_length_nm
        plan = ctx.plan
        self._steps = [s for s in plan.step_climbs if s.at_nm > toc.distance_nm]
        for s in plan.step_climbs:
            if s.at_nm <= toc.distance_nm:
                ctx.warn(
                    f"step climb at {s.at_nm:g} nm skipped: it is before the top of climb "
                    f"({toc.distance_nm:.1f} nm)"
                )
        self._next_step = 0
        self._leg_start_nm = toc.distance_nm  # where the current run of waypoints started

    def _extend(self) -> None:
        """Generate the next cruise segment, or the next step climb when its point is reached."""
        ctx, plan, st = self._ctx, self._ctx.plan, self._state
        spacing = plan.waypoint_spacing_nm
        next_step_nm = (
            self._steps[self._next_step].at_nm if self._next_step < len(self._steps) else None
        )
        if next_step_nm is not None and st.distance_nm >= next_step_nm - 1e-9:
            step = self._steps[self._next_step]
            segs: list[Segment] = []
            target = min(step.altitude_ft, ctx.pdb.aircraft.max_altitude_ft)
            self._state = walk_bands(
                ctx, ctx.pdb.climb_mach, "step_climb", "mach", plan.climb_mach, st, target, segs
            )
            self._pieces.extend(_Piece(s, self._next_step) for s in segs)
            self._next_step += 1
            self._leg_start_nm = self._state.distance_nm
            return
        # Waypoints are equidistant from where this run of cruise started (TOC or the end of a
        # step climb); the segment before a step climb is whatever distance remains.
        k = round((st.distance_nm - self._leg_start_nm) / spacing)
        end_nm = self._leg_start_nm + (k + 1) * spacing
        if next_step_nm is not None:
            end_nm = min(end_nm, next_step_nm)
        end_nm = min(end_nm, self._route_length_nm)
        if end_nm <= st.distance_nm + 1e-9:
            end_nm = st.distance_nm + spacing  # past the route end; only for the TOD search
        seg = cruise_segment(ctx, st, end_nm)
        self._pieces.append(_Piece(seg, -1))
        self._state = State(seg.end_nm, st.altitude_ft, seg.end_weight_kg)

    def until(self, tod_nm: float) -> tuple[list[Segment], State, int]:
        """Segments from the TOC to `tod_nm`, the state there and how many step climbs were flown.

        A step climb that would not end before the TOD is left out and the cruise goes on at the
        altitude before it.
        """
        while not self._pieces or self._pieces[-1].segment.end_nm < tod_nm:
            self._extend()
        out: list[Segment] = []
        steps_flown = 0
        for piece in self._pieces:
            seg = piece.segment
            if seg.end_nm <= tod_nm + 1e-9:
                out.append(seg)
                steps_flown = max(steps_flown, piece.step_index + 1)
                continue
            if piece.step_index >= 0:
                # cut inside a step climb: drop the step climb's segments flown so far
                while out and out[-1].phase == "step_climb":
                    out.pop()
                steps_flown = piece.step_index
                start = (
                    State(out[-1].end_nm, out[-1].end_altitude_ft, out[-1].end_weight_kg)
                    if out
                    else None
                )
            else:
                start = State(seg.start_nm, seg.start_altitude_ft, seg.start_weight_kg)
            if start is None:
                raise AssertionError("an en-route part cannot start with a step climb")
            if tod_nm > start.distance_nm + 1e-9:
                out.append(cruise_segment(self._ctx, start, tod_nm))
            break
        last = out[-1] if out else None
        if last is None:
            raise AssertionError("empty en-route part")
        return out, State(last.end_nm, last.end_altitude_ft, last.end_weight_kg), steps_flown


def cruise_segment(ctx: FlightContext, start: State, end_nm: float) -> Segment:
    """One cruise leg: fuel = fuel flow (Cruise Mach table, start weight) x distance / TAS."""
    plan = ctx.plan
    if start.weight_kg < ctx.pdb.aircraft.oew_kg:
        check_weight(ctx, start.weight_kg)
    isa = plan.isa_dev_at(start.distance_nm)
    mach = plan.cruise_mach
    ff_kg_h = ctx.pdb.cruise_mach.lookup(
        "fuel_flow_kg_h", mach, start.weight_kg, isa, start.altitude_ft
    )
    tas = atm.mach_to_tas_kt(mach, start.altitude_ft, isa)
    dist = end_nm - start.distance_nm
    time_s = dist / tas * 3600.0
    return Segment(
        phase="cruise",
        start_nm=start.distance_nm,
        end_nm=end_nm,
        start_altitude_ft=start.altitude_ft,
        end_altitude_ft=start.altitude_ft,
        start_tas_kt=tas,
        end_tas_kt=tas,
        speed=speed_label("mach", mach),
        start_weight_kg=start.weight_kg,
        fuel_kg=ff_kg_h * time_s / 3600.0,
        time_s=time_s,
        isa_dev_c=isa,
    )
