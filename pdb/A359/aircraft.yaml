format: vnav-pdb/1
name: A359
description: Airbus A350-900, Trent XWB-84 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 280000.0
  oew_kg: 142400.0
  mlw_kg: 205000.0
  max_altitude_ft: 42000.0
  vmo_kt: 340.0
  mmo: 0.89
  fuel_capacity_kg: 110524.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.85
  cruise_mach: 0.85
  cruise_altitude_ft: 36000.0
  descent_mach: 0.85
  descent_ias_kt: 300.0
  taxi_kg: 454.0
lto:
  weight_kg:
  - 142400.0
  - 176800.0
  - 211200.0
  - 245600.0
  - 280000.0
  takeoff_fuel_kg:
  - 318.99
  - 407.85
  - 508.18
  - 623.67
  - 761.62
  takeoff_time_s:
  - 63.87
  - 81.73
  - 101.92
  - 125.31
  - 153.43
  takeoff_distance_nm:
  - 2.91
  - 3.74
  - 4.7
  - 5.84
  - 7.25
  approach_fuel_kg:
  - 170.01
  - 170.59
  - 190.54
  - 224.45
  - 272.42
  approach_time_s:
  - 281.1
  - 274.1
  - 266.1
  - 258.1
  - 251.1
  approach_distance_nm:
  - 13.63
  - 13.33
  - 12.95
  - 12.55
  - 12.17
build:
  model: openap 2.6.2
  engine: Trent XWB-84
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.022, k 0.043) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 31.9 deg, t/c 0.12; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 57200
    climb_accel: 14040
    climb_mach: 110000
    cruise_mach: 144320
    descent_mach: 40000
    descent_decel: 20280
    descent_ias: 20800
  cells_beyond_envelope:
    climb_ias: 12416
    climb_accel: 2274
    climb_mach: 66085
    cruise_mach: 68680
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: OpenAP mfc 140795.0 L at 0.785 kg/L
