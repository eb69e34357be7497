aircraft: E190
origin: CYUL
destination: {lat: 49.2}
weight_kg: 45000
