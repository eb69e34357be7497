aircraft: E190
origin: CYUL
destination: CYVR
