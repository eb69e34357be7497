# Paper flight A3: Aircraft A Montreal - Toronto, heavy, slower.
name: A333 CYUL-CYYZ flight 3
aircraft: A333
origin: CYUL
destination: CYYZ
weight_kg: 220000
cruise_altitude_ft: 25000
cruise_mach: 0.76
climb_ias_kt: 280
climb_mach: 0.76
descent_mach: 0.76
descent_ias_kt: 280
