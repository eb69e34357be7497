format: vnav-pdb/1
name: A333
description: Airbus A330-300, Trent 772 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 242000.0
  oew_kg: 122780.0
  mlw_kg: 188000.0
  max_altitude_ft: 41000.0
  vmo_kt: 330.0
  mmo: 0.86
  fuel_capacity_kg: 76561.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.82
  cruise_mach: 0.82
  cruise_altitude_ft: 36000.0
  descent_mach: 0.82
  descent_ias_kt: 300.0
  taxi_kg: 421.2
lto:
  weight_kg:
  - 122780.0
  - 152585.0
  - 182390.0
  - 212195.0
  - 242000.0
  takeoff_fuel_kg:
  - 361.16
  - 463.2
  - 579.77
  - 716.64
  - 879.34
  takeoff_time_s:
  - 64.93
  - 83.41
  - 104.81
  - 130.03
  - 160.22
  takeoff_distance_nm:
  - 2.91
  - 3.76
  - 4.77
  - 5.99
  - 7.46
  approach_fuel_kg:
  - 128.03
  - 126.72
  - 147.28
  - 183.24
  - 235.31
  approach_time_s:
  - 311.27
  - 298.27
  - 286.27
  - 276.27
  - 267.27
  approach_distance_nm:
  - 14.69
  - 14.11
  - 13.54
  - 13.03
  - 12.56
build:
  model: openap 2.6.2
  engine: Trent 772
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.022, k 0.041) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 29.7 deg, t/c 0.11; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 55770
    climb_accel: 14040
    climb_mach: 94380
    cruise_mach: 127600
    descent_mach: 34320
    descent_decel: 20280
    descent_ias: 20280
  cells_beyond_envelope:
    climb_ias: 10748
    climb_accel: 2224
    climb_mach: 51159
    cruise_mach: 53245
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '97530.0 L at 0.785 kg/L: Airbus A330 Aircraft Characteristics - Airport and Maintenance
      Planning, Dec 01/25 (https://www.aircraft.airbus.com/sites/g/files/jlcbta126/files/2025-12/AC_A330_20251201.pdf),
      2-1-1 General Aircraft Characteristics Data: usable fuel, A330-300 (A330-343, RR Trent 772) without
      centre tank 97,530 L; 139,090 L with the optional centre tank (MOD 204025, offered with the 242
      t weight variants). As summarised, citing that section and EASA TCDS EASA.A.004, in a public research
      note (''Stock MSFS A330-300 (RR) vs A330-343 WV081: collected data''); the document''s table itself
      was not read'
