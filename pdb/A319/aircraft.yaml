format: vnav-pdb/1
name: A319
description: Airbus A319, V2524-A5 engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 75500.0
  oew_kg: 40800.0
  mlw_kg: 62500.0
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
  taxi_kg: 207.5
lto:
  weight_kg:
  - 40800.0
  - 49475.0
  - 58150.0
  - 66825.0
  - 75500.0
  takeoff_fuel_kg:
  - 110.34
  - 137.52
  - 169.24
  - 204.37
  - 245.27
  takeoff_time_s:
  - 64.38
  - 80.22
  - 98.76
  - 119.29
  - 143.2
  takeoff_distance_nm:
  - 2.81
  - 3.5
  - 4.34
  - 5.28
  - 6.39
  approach_fuel_kg:
  - 81.03
  - 77.38
  - 87.65
  - 105.08
  - 129.71
  approach_time_s:
  - 371.35
  - 348.35
  - 332.35
  - 318.35
  - 307.35
  approach_distance_nm:
  - 16.84
  - 15.84
  - 15.1
  - 14.42
  - 13.86
build:
  model: openap 2.6.2
  engine: V2524-A5
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.02, k 0.039) and wave drag 20 (M - Mcr)^4 above the Korn equation's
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
    climb_ias: 7865
    climb_accel: 1286
    climb_mach: 25071
    cruise_mach: 26890
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: '24210.0 L at 0.785 kg/L: Airbus, All About the A320 Family, Technical appendices (May
      2009), A319 Key data: fuel capacity basic 24 210 litres, 6 400 USG (options up to 30 190 litres,
      7 980 USG); engine family not stated there; third-party upload read at https://fr.scribd.com/doc/30183955/All-About-Airbus-A-320-Family;
      not the A319 AC''s 2-1-1 table, which was not read'
