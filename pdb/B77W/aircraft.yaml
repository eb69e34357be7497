format: vnav-pdb/1
name: B77W
description: Boeing 777-300ER, GE90-115B engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 351500.0
  oew_kg: 167800.0
  mlw_kg: 251300.0
  max_altitude_ft: 42000.0
  vmo_kt: 330.0
  mmo: 0.89
  fuel_capacity_kg: 142307.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.84
  cruise_mach: 0.84
  cruise_altitude_ft: 36000.0
  descent_mach: 0.84
  descent_ias_kt: 300.0
  taxi_kg: 532.0
lto:
  weight_kg:
  - 167800.0
  - 213725.0
  - 259650.0
  - 305575.0
  - 351500.0
  takeoff_fuel_kg:
  - 412.25
  - 540.16
  - 686.27
  - 856.62
  - 1060.48
  takeoff_time_s:
  - 50.41
  - 66.16
  - 84.2
  - 105.39
  - 130.8
  takeoff_distance_nm:
  - 2.31
  - 3.06
  - 3.93
  - 4.99
  - 6.29
  approach_fuel_kg:
  - 287.72
  - 290.65
  - 339.05
  - 417.57
  - 524.64
  approach_time_s:
  - 289.19
  - 271.19
  - 258.19
  - 246.19
  - 237.19
  approach_distance_nm:
  - 14.27
  - 13.38
  - 12.69
  - 12.05
  - 11.54
build:
  model: openap 2.6.2
  engine: GE90-115B
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.024, k 0.043) and wave drag 20 (M - Mcr)^4 above the Korn equation's
    critical Mach (kappa 0.95, sweep 31.6 deg, t/c 0.12; Gur, Mason & Schetz 2010)
  cells:
    climb_ias: 57200
    climb_accel: 14040
    climb_mach: 110000
    cruise_mach: 144320
    descent_mach: 40000
    descent_decel: 20280
    descent_ias: 20800
  cells_beyond_envelope:
    climb_ias: 8759
    climb_accel: 556
    climb_mach: 45659
    cruise_mach: 49595
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '181283.0 L at 0.785 kg/L: Boeing 777-200LR/-300ER/777F Airplane Characteristics for
      Airport Planning, D6-58329-2 Rev G (December 2024), 2.1.1 General Characteristics: Model 777-200LR,
      -300ER, 777F: usable fuel 47,890 US gal, 181,283 L; public verbatim transcription: Horizon-42/thesis,
      docs/reference_speeds/excerpts/boeing_777LR-300ER_2.1_weights.txt (commit 53ae8e80), of https://www.boeing.com/content/dam/boeing/v2/airports/acaps/777-200LR-300ER-F_Rev_G.pdf'
