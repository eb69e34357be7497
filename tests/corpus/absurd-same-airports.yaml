aircraft: E190
origin: CYUL
destination: YUL
weight_kg: 45000
