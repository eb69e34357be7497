# Paper flight B5: Aircraft B Montreal - Vancouver, faster.
name: E190 CYUL-CYVR flight 5
aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 46000
cruise_altitude_ft: 37000
cruise_mach: 0.80
climb_ias_kt: 300
climb_mach: 0.78
descent_mach: 0.80
descent_ias_kt: 300
