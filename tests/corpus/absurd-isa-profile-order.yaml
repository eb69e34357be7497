aircraft: E190
origin: CYUL
destination: CYVR
weight_kg: 45000
isa_dev_c:
  - {at_nm: 500, isa_dev_c: 5}
  - {at_nm: 100, isa_dev_c: 0}
