# Paper flight B1: Aircraft B (here the E190, MTOW 50.3 t) Los Angeles - Minneapolis.
name: E190 KLAX-KMSP flight 1
aircraft: E190
origin: KLAX
destination: KMSP
weight_kg: 44000
cruise_altitude_ft: 35000
cruise_mach: 0.78
climb_ias_kt: 290
climb_mach: 0.76
descent_mach: 0.78
descent_ias_kt: 290
