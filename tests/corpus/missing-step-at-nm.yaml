aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
step_climbs:
  - altitude_ft: 39000
