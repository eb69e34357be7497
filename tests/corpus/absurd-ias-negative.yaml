aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
climb_ias_kt: -250
