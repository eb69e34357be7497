# Paper flight A2: Aircraft A Montreal - Toronto, medium weight, faster.
name: A333 CYUL-CYYZ flight 2
aircraft: A333
origin: CYUL
destination: CYYZ
weight_kg: 200000
cruise_altitude_ft: 27000
cruise_mach: 0.80
climb_ias_kt: 300
climb_mach: 0.80
descent_mach: 0.80
descent_ias_kt: 300
