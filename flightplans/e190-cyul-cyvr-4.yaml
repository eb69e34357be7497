# Paper flight B4: Aircraft B Montreal - Vancouver (about 1,960 nm).
name: E190 CYUL-CYVR flight 4
aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 47000
cruise_altitude_ft: 35000
cruise_mach: 0.78
climb_ias_kt: 290
climb_mach: 0.76
descent_mach: 0.78
descent_ias_kt: 290
