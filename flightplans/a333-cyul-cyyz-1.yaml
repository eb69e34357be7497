# Paper flight A1: Aircraft A (here the A330-300, MTOW 242 t) Montreal - Toronto, light.
name: A333 CYUL-CYYZ flight 1
aircraft: A333
origin: CYUL
destination: CYYZ
weight_kg: 180000
cruise_altitude_ft: 29000
cruise_mach: 0.78
climb_ias_kt: 290
climb_mach: 0.78
descent_mach: 0.78
descent_ias_kt: 290
