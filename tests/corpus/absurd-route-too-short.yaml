aircraft: E190
origin: CYUL
destination: {lat: 45.48, lon: -73.74}
weight_kg: 45000
