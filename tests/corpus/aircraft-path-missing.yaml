aircraft: ./no-such-pdb
origin: CYUL
destination: CYVR
weight_kg: 45000
