aircraft: E190
origin: 45.5
destination: CYVR
weight_kg: 45000
