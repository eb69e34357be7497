aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
tolerance_nm: 1e9
