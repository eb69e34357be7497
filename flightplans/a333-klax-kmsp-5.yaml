# Paper flight A5: Aircraft A Los Angeles - Minneapolis, heavier and lower.
name: A333 KLAX-KMSP flight 5
aircraft: A333
origin: KLAX
destination: KMSP
weight_kg: 195000
cruise_altitude_ft: 33000
cruise_mach: 0.80
climb_ias_kt: 300
climb_mach: 0.80
descent_mach: 0.80
descent_ias_kt: 290
