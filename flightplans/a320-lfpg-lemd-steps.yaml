# A320 Paris CDG - Madrid (about 570 nm) on a warm day, with a step climb.
name: A320 LFPG-LEMD warm, step climb
aircraft: A320
origin: LFPG
destination: LEMD
weight_kg: 70000
cruise_altitude_ft: 35000
cruise_mach: 0.78
climb_ias_kt: 300
climb_mach: 0.78
descent_mach: 0.78
descent_ias_kt: 290
isa_dev_c: 12
step_climbs:
  - at_nm: 250
    altitude_ft: 37000
cost_index: 30
