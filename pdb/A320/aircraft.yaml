format: vnav-pdb/1
name: A320
description: Airbus A320, CFM56-5B4 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 78000.0
  oew_kg: 42600.0
  mlw_kg: 66000.0
  max_altitude_ft: 41000.0
  vmo_kt: 350.0
  mmo: 0.82
  fuel_capacity_kg: 19005.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.78
  cruise_mach: 0.78
  cruise_altitude_ft: 36000.0
  descent_mach: 0.78
  descent_ias_kt: 300.0
  taxi_kg: 166.9
lto:
  weight_kg:
  - 42600.0
  - 51450.0
  - 60300.0
  - 69150.0
  - 78000.0
  takeoff_fuel_kg:
  - 126.51
  - 158.14
  - 192.19
  - 230.51
  - 275.93
  takeoff_time_s:
  - 62.7
  - 78.55
  - 95.5
  - 114.76
  - 137.62
  takeoff_distance_nm:
  - 2.77
  - 3.51
  - 4.28
  - 5.19
  - 6.28
  approach_fuel_kg:
  - 109.56
  - 101.36
  - 103.52
  - 115.56
  - 133.71
  approach_time_s:
  - 371.45
  - 343.45
  - 323.45
  - 307.45
  - 294.45
  approach_distance_nm:
  - 17.84
  - 16.49
  - 15.49
  - 14.66
  - 13.97
build:
  model: openap 2.6.2
  engine: CFM56-5B4
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.018, k 0.039) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 25 deg, t/c 0.12; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 55770
    climb_accel: 14040
    climb_mach: 77220
    cruise_mach: 110000
    descent_mach: 28080
    descent_decel: 20280
    descent_ias: 20280
  cells_beyond_envelope:
    climb_ias: 7491
    climb_accel: 601
    climb_mach: 19929
    cruise_mach: 22395
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: OpenAP mfc 24210.0 L at 0.785 kg/L
