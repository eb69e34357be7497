# Paper flight A4: Aircraft A Los Angeles - Minneapolis (about 1,324 nm).
name: A333 KLAX-KMSP flight 4
aircraft: A333
origin: KLAX
destination: KMSP
weight_kg: 185000
cruise_altitude_ft: 35000
cruise_mach: 0.82
climb_ias_kt: 300
climb_mach: 0.80
descent_mach: 0.82
descent_ias_kt: 300
