format: vnav-pdb/1
name: B38M
description: Boeing 737 MAX 8, LEAP-1B engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 82000.0
  oew_kg: 45000.0
  mlw_kg: 66300.0
  max_altitude_ft: 41000.0
  vmo_kt: 340.0
  mmo: 0.82
  fuel_capacity_kg: 20266.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.79
  cruise_mach: 0.79
  cruise_altitude_ft: 36000.0
  descent_mach: 0.79
  descent_ias_kt: 300.0
  taxi_kg: 138.8
lto:
  weight_kg:
  - 45000.0
  - 54250.0
  - 63500.0
  - 72750.0
  - 82000.0
  takeoff_fuel_kg:
  - 111.04
  - 139.28
  - 171.27
  - 208.11
  - 254.38
  takeoff_time_s:
  - 71.79
  - 90.06
  - 110.91
  - 134.83
  - 165.09
  takeoff_distance_nm:
  - 3.14
  - 3.96
  - 4.92
  - 6.01
  - 7.44
  approach_fuel_kg:
  - 62.81
  - 68.41
  - 79.98
  - 96.76
  - 117.9
  approach_time_s:
  - 330.01
  - 314.01
  - 301.01
  - 290.01
  - 280.01
  approach_distance_nm:
  - 15.31
  - 14.57
  - 13.93
  - 13.37
  - 12.85
build:
  model: openap 2.6.2
  engine: LEAP-1B
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.02, k 0.042) and wave drag 20 (M - Mcr)^4 above the Korn equation's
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
    climb_ias: 9025
    climb_accel: 1273
    climb_mach: 27572
    cruise_mach: 30530
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '25816.0 L at 0.785 kg/L: Boeing 737 MAX Airplane Characteristics for Airport Planning,
      D6-38A004 Rev K (July 2025), 2.1.2 General Characteristics: Model 737-8: usable fuel 6,820 US gal,
      25,816 L (every weight); public verbatim transcription: Horizon-42/thesis, docs/reference_speeds/excerpts/boeing_737MAX_2.1_weights.txt
      (commit 53ae8e80), of https://www.boeing.com/content/dam/boeing/v2/airports/acaps/737MAX_RevK.pdf'
