format: vnav-pdb/1
name: B738
description: Boeing 737-800, CFM56-7B26 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 79000.0
  oew_kg: 41400.0
  mlw_kg: 66300.0
  max_altitude_ft: 41000.0
  vmo_kt: 340.0
  mmo: 0.82
  fuel_capacity_kg: 20429.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.79
  cruise_mach: 0.79
  cruise_altitude_ft: 36000.0
  descent_mach: 0.79
  descent_ias_kt: 300.0
  taxi_kg: 176.3
lto:
  weight_kg:
  - 41400.0
  - 50800.0
  - 60200.0
  - 69600.0
  - 79000.0
  takeoff_fuel_kg:
  - 119.28
  - 149.54
  - 186.09
  - 223.53
  - 270.52
  takeoff_time_s:
  - 57.02
  - 71.47
  - 89.04
  - 106.98
  - 129.65
  takeoff_distance_nm:
  - 2.54
  - 3.18
  - 4.01
  - 4.83
  - 5.93
  approach_fuel_kg:
  - 80.27
  - 75.32
  - 79.32
  - 90.09
  - 106.36
  approach_time_s:
  - 323.1
  - 303.1
  - 287.1
  - 275.1
  - 264.1
  approach_distance_nm:
  - 15.98
  - 15.01
  - 14.2
  - 13.55
  - 12.96
build:
  model: openap 2.6.2
  engine: CFM56-7B26
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.019, k 0.042) and wave drag 20 (M - Mcr)^4 above the Korn equation's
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
    climb_ias: 7006
    climb_accel: 401
    climb_mach: 17711
    cruise_mach: 20240
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '26024.0 L at 0.785 kg/L: Boeing 737 Airplane Characteristics for Airport Planning,
      D6-58325-7 Rev C (October 2025), 2.1.3 General Characteristics: Model 737-800, -800W, -800BCF: usable
      fuel 6,875 US gal, 26,024 L (every weight); public verbatim transcription: Horizon-42/thesis, docs/reference_speeds/excerpts/boeing_737NG_2.1_weights.txt
      (commit 53ae8e80), of https://www.boeing.com/content/dam/boeing/v2/airports/acaps/737NG_REV_C.pdf'
