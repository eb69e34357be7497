aircraft: B999
origin: CYUL
destination: CYVR
weight_kg: 45000
