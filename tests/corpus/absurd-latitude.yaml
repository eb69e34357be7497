aircraft: E190
origin: CYUL
destination: {lat: 91, lon: 0}
weight_kg: 45000
