format: vnav-pdb/1
name: A20N
description: Airbus A320neo, PW1127G-JM engines
source: built by vnav 0.1.0 from OpenAP 2.6.2 aircraft data (drag polar, wing, engine, fuel-flow model)
license: GPL-3.0-only (derived from OpenAP's aircraft data, https://github.com/junzis/openap; see pdb/LICENSE)
limits:
  mtow_kg: 79000.0
  oew_kg: 44300.0
  mlw_kg: 66000.0
  max_altitude_ft: 41000.0
  vmo_kt: 350.0
  mmo: 0.82
  fuel_capacity_kg: 23314.0
defaults:
  climb_ias_kt: 300.0
  climb_mach: 0.78
  cruise_mach: 0.78
  cruise_altitude_ft: 36000.0
  descent_mach: 0.78
  descent_ias_kt: 300.0
  taxi_kg: 124.8
lto:
  weight_kg:
  - 44300.0
  - 52975.0
  - 61650.0
  - 70325.0
  - 79000.0
  takeoff_fuel_kg:
  - 88.38
  - 110.06
  - 131.96
  - 157.12
  - 185.29
  takeoff_time_s:
  - 62.63
  - 78.11
  - 93.72
  - 111.66
  - 131.74
  takeoff_distance_nm:
  - 2.73
  - 3.44
  - 4.14
  - 4.96
  - 5.88
  approach_fuel_kg:
  - 63.83
  - 58.95
  - 60.15
  - 67.14
  - 77.9
  approach_time_s:
  - 376.45
  - 347.45
  - 327.45
  - 311.45
  - 298.45
  approach_distance_nm:
  - 18.15
  - 16.75
  - 15.73
  - 14.9
  - 14.2
build:
  model: openap 2.6.2
  engine: PW1127G-JM
  thrust: maximum climb thrust in climb and acceleration, idle (7 % of take-off) in descent and deceleration,
    thrust = drag in cruise
  energy_share_accel: 0.3
  min_rate_of_climb_fpm: 100.0
  drag: OpenAP's clean polar (CD0 0.017, k 0.038) and wave drag 20 (M - Mcr)^4 above the Korn equation's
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
    climb_ias: 6029
    climb_accel: 31
    climb_mach: 10562
    cruise_mach: 12795
    descent_mach: 0
    descent_decel: 0
    descent_ias: 0
  fuel_planning:
    lto: 'sea-level airport, ISA, still air: take-off thrust to the lift-off and initial-climb speeds
      of OpenAP WRAP (flaps 15), level acceleration to 250 kt at 2,000 ft; level deceleration at idle
      to WRAP''s final-approach speed, 3 degree glide path (flaps 30, gear down)'
    holding: minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag
    taxi: 13 min at the ICAO databank's idle fuel flow
    fuel_capacity: OpenAP mfc 29700.0 L at 0.785 kg/L
