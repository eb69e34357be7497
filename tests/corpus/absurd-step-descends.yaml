aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
cruise_altitude_ft: 37000
step_climbs:
  - {at_nm: 500, altitude_ft: 35000}
