# B737-800 New York JFK - Miami (about 950 nm) via Washington Dulles, temperature varying along
# the route, two step climbs (the second +2,000 ft by default).
name: B738 KJFK-KMIA via KIAD, two step climbs
aircraft: B738
origin: KJFK
via: [KIAD]
destination: KMIA
weight_kg: 76000
cruise_altitude_ft: 33000
cruise_mach: 0.785
climb_ias_kt: 290
climb_mach: 0.78
descent_mach: 0.78
descent_ias_kt: 280
isa_dev_c:
  - {at_nm: 0, isa_dev_c: -5}
  - {at_nm: 500, isa_dev_c: 5}
  - {at_nm: 900, isa_dev_c: 15}
step_climbs:
  - at_nm: 300
    altitude_ft: 35000
  - at_nm: 600
waypoint_spacing_nm: 25
tolerance_nm: 0.2
