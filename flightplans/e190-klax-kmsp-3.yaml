# Paper flight B3: Aircraft B Los Angeles - Minneapolis, heavy and slower.
name: E190 KLAX-KMSP flight 3
aircraft: E190
origin: KLAX
destination: KMSP
weight_kg: 47000
cruise_altitude_ft: 33000
cruise_mach: 0.74
climb_ias_kt: 270
climb_mach: 0.72
descent_mach: 0.74
descent_ias_kt: 270
