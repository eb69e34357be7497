aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: !!str 45000
