aircraft: &ac E190
origin: CYUL
destination: CYVR
weight_kg: 45000
name: *ac
