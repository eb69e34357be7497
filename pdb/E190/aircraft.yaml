format: vnav-pdb/1
name: E190
description: Embraer E190 (LR), CF34-10E5 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 50300.0
  oew_kg: 27753.0
  mlw_kg: 43000.0
  max_altitude_ft: 41000.0
  vmo_kt: 320.0
  mmo: 0.82
  fuel_capacity_kg: 12680.0
defaults:
  climb_ias_kt: 290.0
  climb_mach: 0.78
  cruise_mach: 0.78
  cruise_altitude_ft: 36000.0
  descent_mach: 0.78
  descent_ias_kt: 290.0
  taxi_kg: 132.6
lto:
  weight_kg:
  - 27753.0
  - 33390.0
  - 39026.0
  - 44663.0
  - 50300.0
  takeoff_fuel_kg:
  - 93.77
  - 115.66
  - 140.62
  - 167.03
  - 199.17
  takeoff_time_s:
  - 63.87
  - 78.86
  - 95.99
  - 114.0
  - 136.24
  takeoff_distance_nm:
  - 2.76
  - 3.42
  - 4.18
  - 4.97
  - 5.99
  approach_fuel_kg:
  - 78.77
  - 74.02
  - 79.1
  - 88.74
  - 101.91
  approach_time_s:
  - 359.01
  - 337.01
  - 321.01
  - 308.01
  - 297.01
  approach_distance_nm:
  - 16.75
  - 15.75
  - 14.99
  - 14.34
  - 13.77
build:
  model: openap 2.6.2
  engine: CF34-10E5
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.018, k 0.044) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 23 deg, t/c 0.12; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 55770
    climb_accel: 14040
    climb_mach: 77220
    cruise_mach: 110000
    descent_mach: 28080
    descent_decel: 20280
    descent_ias: 20280
  cells_beyond_envelope:
    climb_ias: 7196
    climb_accel: 685
    climb_mach: 19798
    cruise_mach: 21610
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: OpenAP mfc 16153.0 L at 0.785 kg/L
