aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
name: 2024-01-01
cruise_mach: 2024-01-01
