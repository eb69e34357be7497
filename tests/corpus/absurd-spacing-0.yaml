aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
waypoint_spacing_nm: 0
