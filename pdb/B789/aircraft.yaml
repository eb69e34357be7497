format: vnav-pdb/1
name: B789
description: Boeing 787-9, Trent 1000-K2 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 254000.0
  oew_kg: 128000.0
  mlw_kg: 193000.0
  max_altitude_ft: 42000.0
  vmo_kt: 515.0
  mmo: 0.9
  fuel_capacity_kg: 99247.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.85
  cruise_mach: 0.85
  cruise_altitude_ft: 36000.0
  descent_mach: 0.85
  descent_ias_kt: 300.0
  taxi_kg: 396.2
lto:
  weight_kg:
  - 128000.0
  - 159500.0
  - 191000.0
  - 222500.0
  - 254000.0
  takeoff_fuel_kg:
  - 288.55
  - 371.9
  - 466.06
  - 567.98
  - 693.61
  takeoff_time_s:
  - 61.13
  - 78.87
  - 98.94
  - 120.71
  - 147.71
  takeoff_distance_nm:
  - 2.78
  - 3.61
  - 4.56
  - 5.6
  - 6.94
  approach_fuel_kg:
  - 164.99
  - 163.0
  - 182.44
  - 216.33
  - 263.94
  approach_time_s:
  - 289.1
  - 278.1
  - 268.1
  - 259.1
  - 251.1
  approach_distance_nm:
  - 14.08
  - 13.59
  - 13.09
  - 12.62
  - 12.19
build:
  model: openap 2.6.2
  engine: Trent 1000-K2
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.022, k 0.042) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 32.2 deg, t/c 0.094; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 57200
    climb_accel: 14040
    climb_mach: 114400
    cruise_mach: 148830
    descent_mach: 41600
    descent_decel: 20280
    descent_ias: 20800
  cells_beyond_envelope:
    climb_ias: 9331
    climb_accel: 1455
    climb_mach: 59469
    cruise_mach: 61865
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '126429.0 L at 0.785 kg/L: Boeing 787 Airplane Characteristics for Airport Planning,
      D6-58333 Rev Q (October 2025), 2.1.2 General Characteristics: Model 787-9: usable fuel 33,399 US
      gal, 126,429 L (both weights; ''the same for both General Electric and Rolls Royce engines''); public
      verbatim transcription: Horizon-42/thesis, docs/reference_speeds/excerpts/boeing_787_2.1_weights.txt
      (commit 53ae8e80), of https://www.boeing.com/content/dam/boeing/v2/airports/acaps/787_ACAP_Rev_Q.pdf'
