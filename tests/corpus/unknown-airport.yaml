aircraft: E190
origin: CYUL
destination: ZZZZ
weight_kg: 45000
