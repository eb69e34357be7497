format: vnav-pdb/1
name: A321
description: Airbus A321, CFM56-5B1 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 93500.0
  oew_kg: 48500.0
  mlw_kg: 77800.0
  max_altitude_ft: 41000.0
  vmo_kt: 350.0
  mmo: 0.82
  fuel_capacity_kg: 18879.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.78
  cruise_mach: 0.78
  cruise_altitude_ft: 36000.0
  descent_mach: 0.78
  descent_ias_kt: 300.0
  taxi_kg: 182.5
lto:
  weight_kg:
  - 48500.0
  - 59750.0
  - 71000.0
  - 82250.0
  - 93500.0
  takeoff_fuel_kg:
  - 150.82
  - 192.39
  - 239.56
  - 292.82
  - 360.31
  takeoff_time_s:
  - 62.98
  - 80.49
  - 100.35
  - 122.96
  - 151.9
  takeoff_distance_nm:
  - 2.83
  - 3.64
  - 4.57
  - 5.64
  - 7.06
  approach_fuel_kg:
  - 103.11
  - 102.02
  - 113.83
  - 133.96
  - 160.39
  approach_time_s:
  - 328.08
  - 304.08
  - 287.08
  - 274.08
  - 262.08
  approach_distance_nm:
  - 16.02
  - 14.83
  - 13.95
  - 13.24
  - 12.59
build:
  model: openap 2.6.2
  engine: CFM56-5B1
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.02, k 0.041) and wave drag 20 (M - Mcr)^4 above the Korn equation's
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
    climb_ias: 8489
    climb_accel: 636
    climb_mach: 22435
    cruise_mach: 26120
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '24050.0 L at 0.785 kg/L: Airbus A321 Aircraft Characteristics - Airport and Maintenance
      Planning, Rev. 30 (Mar 01/22), 2-1-1 General Aircraft Characteristics Data: usable fuel capacity,
      A321ceo CFM engines, wing 15,850 L + centre tank 8,200 L, no ACT'
