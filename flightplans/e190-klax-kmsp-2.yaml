# Paper flight B2: Aircraft B Los Angeles - Minneapolis, lighter and higher.
name: E190 KLAX-KMSP flight 2
aircraft: E190
origin: KLAX
destination: KMSP
weight_kg: 42000
cruise_altitude_ft: 37000
cruise_mach: 0.78
climb_ias_kt: 280
climb_mach: 0.76
descent_mach: 0.78
descent_ias_kt: 280
