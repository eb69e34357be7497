format: vnav-pdb/1
name: B752
description: Boeing 757-200, RB211-535E4 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 115600.0
  oew_kg: 58400.0
  mlw_kg: 92200.0
  max_altitude_ft: 41000.0
  vmo_kt: 350.0
  mmo: 0.86
  fuel_capacity_kg: 33507.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.8
  cruise_mach: 0.8
  cruise_altitude_ft: 36000.0
  descent_mach: 0.8
  descent_ias_kt: 300.0
  taxi_kg: 280.8
lto:
  weight_kg:
  - 58400.0
  - 72700.0
  - 87000.0
  - 101300.0
  - 115600.0
  takeoff_fuel_kg:
  - 176.02
  - 223.11
  - 280.07
  - 343.45
  - 420.56
  takeoff_time_s:
  - 53.86
  - 68.23
  - 85.8
  - 105.35
  - 129.32
  takeoff_distance_nm:
  - 2.43
  - 3.07
  - 3.9
  - 4.82
  - 6.0
  approach_fuel_kg:
  - 140.89
  - 150.86
  - 179.19
  - 221.46
  - 274.84
  approach_time_s:
  - 338.38
  - 315.38
  - 298.38
  - 285.38
  - 274.38
  approach_distance_nm:
  - 15.52
  - 14.45
  - 13.63
  - 12.96
  - 12.38
build:
  model: openap 2.6.2
  engine: RB211-535E4
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.021, k 0.049) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 25 deg, t/c 0.12; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 55770
    climb_accel: 14040
    climb_mach: 94380
    cruise_mach: 127600
    descent_mach: 34320
    descent_decel: 20280
    descent_ias: 20280
  cells_beyond_envelope:
    climb_ias: 8111
    climb_accel: 904
    climb_mach: 36609
    cruise_mach: 39335
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '42684.0 L at 0.785 kg/L: Boeing 757 Airplane Characteristics for Airport Planning,
      D6-58327 Rev H (December 2024), 2.1.1 General Characteristics: Model 757-200 (RB211-535C, -535E4,
      -535E4B engines): usable fuel 11,276 US gal, 42,684 L (every weight); public verbatim transcription:
      Horizon-42/thesis, docs/reference_speeds/excerpts/boeing_757_2.1_weights.txt (commit 53ae8e80),
      of https://www.boeing.com/content/dam/boeing/v2/airports/acaps/757_Rev_H.pdf'
