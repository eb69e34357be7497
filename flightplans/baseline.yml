# vnav check baseline: the figures of the flight plans beside it, keyed by file name.
# Rewrite it with `vnav check PLAN... --baseline FILE --update`, and review the diff.
format: vnav-baseline/1
plans:
  a20n-eddf-lppt.yaml:
    aircraft: A20N
    phases:
    - {cost_kg: 219.43, distance_nm: 13.63, fuel_kg: 218.17, phase: climb_ias_250, time_min: 3.018}
    - {cost_kg: 63.24, distance_nm: 5.31, fuel_kg: 62.82, phase: acceleration, time_min: 1.007}
    - {cost_kg: 647.65, distance_nm: 84.8, fuel_kg: 642.41, phase: climb_ias, time_min: 12.562}
    - {cost_kg: 167.39, distance_nm: 29.62, fuel_kg: 165.75, phase: climb_mach, time_min: 3.939}
    - {cost_kg: 963.26, distance_nm: 266.64, fuel_kg: 948.3, phase: cruise, time_min: 35.913}
    - {cost_kg: 67.12, distance_nm: 12.92, fuel_kg: 66.39, phase: step_climb, time_min: 1.746}
    - {cost_kg: 1599.89, distance_nm: 456.15, fuel_kg: 1574.16, phase: cruise, time_min: 61.749}
    - {cost_kg: 22.04, distance_nm: 23.43, fuel_kg: 20.73, phase: descent_mach, time_min: 3.131}
    - {cost_kg: 84.94, distance_nm: 72.19, fuel_kg: 80.39, phase: descent_ias, time_min: 10.935}
    - {cost_kg: 14.93, distance_nm: 9.04, fuel_kg: 14.22, phase: deceleration, time_min: 1.714}
    - {cost_kg: 79.05, distance_nm: 38.12, fuel_kg: 75.53, phase: descent_ias_250, time_min: 8.469}
    totals:
      cost_kg: 3928.94
      distance_nm: 1011.86
      fuel_kg: 3868.87
      time_min: 144.183
      toc_nm: 133.36
      tod_nm: 869.07
  a319-egll-lirf.yaml:
    aircraft: A319
    phases:
    - {cost_kg: 325.01, distance_nm: 15.41, fuel_kg: 323.89, phase: climb_ias_250, time_min: 3.355}
    - {cost_kg: 106.35, distance_nm: 6.61, fuel_kg: 105.94, phase: acceleration, time_min: 1.233}
    - {cost_kg: 1284.31, distance_nm: 126.68, fuel_kg: 1278.21, phase: climb_ias, time_min: 18.301}
    - {cost_kg: 483.75, distance_nm: 65.58, fuel_kg: 480.88, phase: climb_mach, time_min: 8.59}
    - {cost_kg: 2317.7, distance_nm: 444.02, fuel_kg: 2298.08, phase: cruise, time_min: 58.874}
    - {cost_kg: 17.76, distance_nm: 16.21, fuel_kg: 17.05, phase: descent_mach, time_min: 2.13}
    - {cost_kg: 96.63, distance_nm: 67.69, fuel_kg: 93.2, phase: descent_ias, time_min: 10.285}
    - {cost_kg: 12.76, distance_nm: 6.22, fuel_kg: 12.36, phase: deceleration, time_min: 1.182}
    - {cost_kg: 82.04, distance_nm: 32.18, fuel_kg: 79.7, phase: descent_ias_250, time_min: 7.034}
    totals:
      cost_kg: 4726.31
      distance_nm: 780.6
      fuel_kg: 4689.32
      time_min: 110.983
      toc_nm: 214.28
      tod_nm: 658.3
  a320-lfpg-lemd-fuel-plan.yaml:
    aircraft: A320
    phases:
    - {cost_kg: 370.24, distance_nm: 16.47, fuel_kg: 370.24, phase: climb_ias_250, time_min: 3.618}
    - {cost_kg: 112.63, distance_nm: 6.67, fuel_kg: 112.63, phase: acceleration, time_min: 1.256}
    - {cost_kg: 1316.17, distance_nm: 122.68, fuel_kg: 1316.17, phase: climb_ias, time_min: 17.934}
    - {cost_kg: 444.48, distance_nm: 55.45, fuel_kg: 444.48, phase: climb_mach, time_min: 7.329}
    - {cost_kg: 1424.57, distance_nm: 239.26, fuel_kg: 1424.57, phase: cruise, time_min: 32.075}
    - {cost_kg: 28.77, distance_nm: 19.14, fuel_kg: 28.77, phase: descent_mach, time_min: 2.528}
    - {cost_kg: 131.27, distance_nm: 68.75, fuel_kg: 131.27, phase: descent_ias, time_min: 10.327}
    - {cost_kg: 23.77, distance_nm: 8.74, fuel_kg: 23.77, phase: deceleration, time_min: 1.645}
    - {cost_kg: 125.43, distance_nm: 36.49, fuel_kg: 125.43, phase: descent_ias_250, time_min: 8.048}
    totals:
      cost_kg: 3977.34
      distance_nm: 573.67
      fuel_kg: 3977.34
      time_min: 84.761
      toc_nm: 201.28
      tod_nm: 440.54
  a320-lfpg-lemd-steps.yaml:
    aircraft: A320
    phases:
    - {cost_kg: 379.85, distance_nm: 17.19, fuel_kg: 378.01, phase: climb_ias_250, time_min: 3.698}
    - {cost_kg: 120.97, distance_nm: 7.29, fuel_kg: 120.3, phase: acceleration, time_min: 1.342}
    - {cost_kg: 1375.95, distance_nm: 130.82, fuel_kg: 1366.62, phase: climb_ias, time_min: 18.653}
    - {cost_kg: 390.04, distance_nm: 48.99, fuel_kg: 386.9, phase: climb_mach, time_min: 6.291}
    - {cost_kg: 276.18, distance_nm: 45.71, fuel_kg: 273.21, phase: cruise, time_min: 5.939}
    - {cost_kg: 172.56, distance_nm: 23.49, fuel_kg: 171.03, phase: step_climb, time_min: 3.063}
    - {cost_kg: 937.61, distance_nm: 158.73, fuel_kg: 927.24, phase: cruise, time_min: 20.721}
    - {cost_kg: 27.86, distance_nm: 18.23, fuel_kg: 26.68, phase: descent_mach, time_min: 2.359}
    - {cost_kg: 156.4, distance_nm: 79.16, fuel_kg: 150.47, phase: descent_ias, time_min: 11.87}
    - {cost_kg: 20.76, distance_nm: 7.39, fuel_kg: 20.06, phase: deceleration, time_min: 1.386}
    - {cost_kg: 127.28, distance_nm: 36.65, fuel_kg: 123.33, phase: descent_ias_250, time_min: 7.913}
    totals:
      cost_kg: 3985.46
      distance_nm: 573.65
      fuel_kg: 3943.84
      time_min: 83.236
      toc_nm: 204.29
      tod_nm: 432.22
  a321-kjfk-klax.yaml:
    aircraft: A321
    phases:
    - {cost_kg: 547.94, distance_nm: 21.53, fuel_kg: 545.55, phase: climb_ias_250, time_min: 4.772}
    - {cost_kg: 163.29, distance_nm: 8.54, fuel_kg: 162.48, phase: acceleration, time_min: 1.622}
    - {cost_kg: 2226.62, distance_nm: 188.8, fuel_kg: 2212.79, phase: climb_ias, time_min: 27.643}
    - {cost_kg: 477.39, distance_nm: 51.67, fuel_kg: 473.97, phase: climb_mach, time_min: 6.836}
    - {cost_kg: 4811.8, distance_nm: 629.47, fuel_kg: 4769.98, phase: cruise, time_min: 83.642}
    - {cost_kg: 237.92, distance_nm: 27.28, fuel_kg: 236.11, phase: step_climb, time_min: 3.628}
    - {cost_kg: 7739.45, distance_nm: 1097.35, fuel_kg: 7666.8, phase: cruise, time_min: 145.301}
    - {cost_kg: 18.46, distance_nm: 11.23, fuel_kg: 17.73, phase: descent_mach, time_min: 1.461}
    - {cost_kg: 157.71, distance_nm: 74.24, fuel_kg: 152.1, phase: descent_ias, time_min: 11.225}
    - {cost_kg: 20.44, distance_nm: 6.77, fuel_kg: 19.8, phase: deceleration, time_min: 1.28}
    - {cost_kg: 125.6, distance_nm: 33.67, fuel_kg: 121.94, phase: descent_ias_250, time_min: 7.319}
    totals:
      cost_kg: 16526.62
      distance_nm: 2150.54
      fuel_kg: 16379.25
      time_min: 294.731
      toc_nm: 270.53
      tod_nm: 2024.63
  a333-cyul-cyyz-1.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 825.55, distance_nm: 15.21, fuel_kg: 825.55, phase: climb_ias_250, time_min: 3.341}
    - {cost_kg: 190.7, distance_nm: 4.9, fuel_kg: 190.7, phase: acceleration, time_min: 0.94}
    - {cost_kg: 2803.13, distance_nm: 123.69, fuel_kg: 2803.13, phase: climb_ias, time_min: 18.649}
    - {cost_kg: 530.79, distance_nm: 40.58, fuel_kg: 530.79, phase: cruise, time_min: 5.474}
    - {cost_kg: 150.13, distance_nm: 55.64, fuel_kg: 150.13, phase: descent_ias, time_min: 8.659}
    - {cost_kg: 20.99, distance_nm: 5.52, fuel_kg: 20.99, phase: deceleration, time_min: 1.058}
    - {cost_kg: 136.89, distance_nm: 28.9, fuel_kg: 136.89, phase: descent_ias_250, time_min: 6.373}
    totals:
      cost_kg: 4658.18
      distance_nm: 274.43
      fuel_kg: 4658.18
      time_min: 44.495
      toc_nm: 143.8
      tod_nm: 184.38
  a333-cyul-cyyz-2.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 971.6, distance_nm: 18.1, fuel_kg: 971.6, phase: climb_ias_250, time_min: 3.975}
    - {cost_kg: 294.33, distance_nm: 7.84, fuel_kg: 294.33, phase: acceleration, time_min: 1.475}
    - {cost_kg: 3410.64, distance_nm: 152.5, fuel_kg: 3410.64, phase: climb_ias, time_min: 22.634}
    - {cost_kg: 137.07, distance_nm: 9.45, fuel_kg: 137.07, phase: cruise, time_min: 1.275}
    - {cost_kg: 133.03, distance_nm: 49.97, fuel_kg: 133.03, phase: descent_ias, time_min: 7.631}
    - {cost_kg: 26.6, distance_nm: 7.14, fuel_kg: 26.6, phase: deceleration, time_min: 1.344}
    - {cost_kg: 139.33, distance_nm: 29.42, fuel_kg: 139.33, phase: descent_ias_250, time_min: 6.487}
    totals:
      cost_kg: 5112.61
      distance_nm: 274.43
      fuel_kg: 5112.61
      time_min: 44.821
      toc_nm: 178.44
      tod_nm: 187.89
  a333-cyul-cyyz-3.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 1142.57, distance_nm: 21.49, fuel_kg: 1142.57, phase: climb_ias_250, time_min: 4.718}
    - {cost_kg: 193.98, distance_nm: 4.82, fuel_kg: 193.98, phase: acceleration, time_min: 0.942}
    - {cost_kg: 2935.33, distance_nm: 111.32, fuel_kg: 2935.33, phase: climb_ias, time_min: 18.1}
    - {cost_kg: 849.57, distance_nm: 53.49, fuel_kg: 849.57, phase: cruise, time_min: 7.934}
    - {cost_kg: 145.51, distance_nm: 49.3, fuel_kg: 145.51, phase: descent_ias, time_min: 8.186}
    - {cost_kg: 17.06, distance_nm: 4.39, fuel_kg: 17.06, phase: deceleration, time_min: 0.859}
    - {cost_kg: 140.28, distance_nm: 29.62, fuel_kg: 140.28, phase: descent_ias_250, time_min: 6.532}
    totals:
      cost_kg: 5424.29
      distance_nm: 274.42
      fuel_kg: 5424.29
      time_min: 47.27
      toc_nm: 137.62
      tod_nm: 191.11
  a333-klax-kmsp-4.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 860.08, distance_nm: 15.89, fuel_kg: 860.08, phase: climb_ias_250, time_min: 3.491}
    - {cost_kg: 258.95, distance_nm: 6.9, fuel_kg: 258.95, phase: acceleration, time_min: 1.298}
    - {cost_kg: 3878.54, distance_nm: 191.39, fuel_kg: 3878.54, phase: climb_ias, time_min: 27.292}
    - {cost_kg: 867.55, distance_nm: 59.5, fuel_kg: 867.55, phase: climb_mach, time_min: 7.669}
    - {cost_kg: 10959.56, distance_nm: 958.13, fuel_kg: 10959.56, phase: cruise, time_min: 121.626}
    - {cost_kg: 13.18, distance_nm: 6.87, fuel_kg: 13.18, phase: descent_mach, time_min: 0.866}
    - {cost_kg: 151.11, distance_nm: 60.19, fuel_kg: 151.11, phase: descent_ias, time_min: 8.865}
    - {cost_kg: 25.05, distance_nm: 6.72, fuel_kg: 25.05, phase: deceleration, time_min: 1.265}
    - {cost_kg: 135.33, distance_nm: 28.57, fuel_kg: 135.33, phase: descent_ias_250, time_min: 6.3}
    totals:
      cost_kg: 17149.35
      distance_nm: 1334.17
      fuel_kg: 17149.35
      time_min: 178.672
      toc_nm: 273.68
      tod_nm: 1231.82
  a333-klax-kmsp-5.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 933.03, distance_nm: 17.33, fuel_kg: 933.03, phase: climb_ias_250, time_min: 3.807}
    - {cost_kg: 281.76, distance_nm: 7.5, fuel_kg: 281.76, phase: acceleration, time_min: 1.412}
    - {cost_kg: 4507.74, distance_nm: 224.98, fuel_kg: 4507.74, phase: climb_ias, time_min: 31.974}
    - {cost_kg: 570.92, distance_nm: 37.95, fuel_kg: 570.92, phase: climb_mach, time_min: 4.868}
    - {cost_kg: 11617.73, distance_nm: 944.19, fuel_kg: 11617.73, phase: cruise, time_min: 121.755}
    - {cost_kg: 3.84, distance_nm: 1.95, fuel_kg: 3.84, phase: descent_mach, time_min: 0.251}
    - {cost_kg: 170.92, distance_nm: 65.78, fuel_kg: 170.92, phase: descent_ias, time_min: 10.0}
    - {cost_kg: 21.05, distance_nm: 5.53, fuel_kg: 21.05, phase: deceleration, time_min: 1.061}
    - {cost_kg: 137.09, distance_nm: 28.95, fuel_kg: 137.09, phase: descent_ias_250, time_min: 6.383}
    totals:
      cost_kg: 18244.06
      distance_nm: 1334.18
      fuel_kg: 18244.06
      time_min: 181.511
      toc_nm: 287.77
      tod_nm: 1231.97
  a333-klax-kmsp-jetstream.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 860.08, distance_nm: 17.26, fuel_kg: 860.08, phase: climb_ias_250, time_min: 3.491}
    - {cost_kg: 258.95, distance_nm: 7.58, fuel_kg: 258.95, phase: acceleration, time_min: 1.298}
    - {cost_kg: 3878.54, distance_nm: 218.62, fuel_kg: 3878.54, phase: climb_ias, time_min: 27.292}
    - {cost_kg: 867.55, distance_nm: 70.02, fuel_kg: 867.55, phase: climb_mach, time_min: 7.669}
    - {cost_kg: 8664.73, distance_nm: 903.86, fuel_kg: 8664.73, phase: cruise, time_min: 95.787}
    - {cost_kg: 13.28, distance_nm: 8.31, fuel_kg: 13.28, phase: descent_mach, time_min: 0.873}
    - {cost_kg: 152.41, distance_nm: 69.86, fuel_kg: 152.41, phase: descent_ias, time_min: 8.942}
    - {cost_kg: 25.21, distance_nm: 7.48, fuel_kg: 25.21, phase: deceleration, time_min: 1.273}
    - {cost_kg: 135.85, distance_nm: 31.17, fuel_kg: 135.85, phase: descent_ias_250, time_min: 6.325}
    totals:
      cost_kg: 14856.6
      distance_nm: 1334.18
      fuel_kg: 14856.6
      time_min: 152.949
      toc_nm: 313.48
      tod_nm: 1217.35
  a359-lfpg-kjfk.yaml:
    aircraft: A359
    phases:
    - {cost_kg: 812.86, distance_nm: 14.19, fuel_kg: 810.76, phase: climb_ias_250, time_min: 3.152}
    - {cost_kg: 257.65, distance_nm: 6.05, fuel_kg: 256.88, phase: acceleration, time_min: 1.152}
    - {cost_kg: 4777.14, distance_nm: 195.43, fuel_kg: 4758.59, phase: climb_ias, time_min: 27.83}
    - {cost_kg: 895.01, distance_nm: 49.15, fuel_kg: 890.82, phase: climb_mach, time_min: 6.282}
    - {cost_kg: 14490.95, distance_nm: 935.17, fuel_kg: 14413.53, phase: cruise, time_min: 116.124}
    - {cost_kg: 463.52, distance_nm: 27.19, fuel_kg: 461.17, phase: step_climb, time_min: 3.513}
    - {cost_kg: 25943.37, distance_nm: 1841.93, fuel_kg: 25790.12, phase: cruise, time_min: 229.889}
    - {cost_kg: 22.19, distance_nm: 7.38, fuel_kg: 21.57, phase: descent_mach, time_min: 0.928}
    - {cost_kg: 201.91, distance_nm: 51.76, fuel_kg: 196.81, phase: descent_ias, time_min: 7.647}
    - {cost_kg: 31.5, distance_nm: 5.46, fuel_kg: 30.81, phase: deceleration, time_min: 1.04}
    - {cost_kg: 178.37, distance_nm: 24.6, fuel_kg: 174.71, phase: descent_ias_250, time_min: 5.483}
    totals:
      cost_kg: 48074.45
      distance_nm: 3158.32
      fuel_kg: 47805.76
      time_min: 403.04
      toc_nm: 264.83
      tod_nm: 3069.12
  b38m-ltfm-omdb.yaml:
    aircraft: B38M
    phases:
    - {cost_kg: 321.08, distance_nm: 18.92, fuel_kg: 320.06, phase: climb_ias_250, time_min: 4.068}
    - {cost_kg: 80.83, distance_nm: 6.17, fuel_kg: 80.54, phase: acceleration, time_min: 1.158}
    - {cost_kg: 1400.7, distance_nm: 176.11, fuel_kg: 1394.35, phase: climb_ias, time_min: 25.41}
    - {cost_kg: 320.09, distance_nm: 54.19, fuel_kg: 318.34, phase: climb_mach, time_min: 6.984}
    - {cost_kg: 5966.29, distance_nm: 1260.72, fuel_kg: 5925.86, phase: cruise, time_min: 161.738}
    - {cost_kg: 6.43, distance_nm: 6.61, fuel_kg: 6.22, phase: descent_mach, time_min: 0.855}
    - {cost_kg: 98.81, distance_nm: 77.27, fuel_kg: 95.84, phase: descent_ias, time_min: 11.849}
    - {cost_kg: 8.65, distance_nm: 4.75, fuel_kg: 8.42, phase: deceleration, time_min: 0.91}
    - {cost_kg: 68.58, distance_nm: 31.19, fuel_kg: 66.89, phase: descent_ias_250, time_min: 6.733}
    totals:
      cost_kg: 8271.45
      distance_nm: 1635.95
      fuel_kg: 8216.53
      time_min: 219.703
      toc_nm: 255.4
      tod_nm: 1516.12
  b738-kjfk-kmia-steps.yaml:
    aircraft: B738
    phases:
    - {cost_kg: 428.78, distance_nm: 17.44, fuel_kg: 428.78, phase: climb_ias_250, time_min: 3.866}
    - {cost_kg: 99.15, distance_nm: 5.21, fuel_kg: 99.15, phase: acceleration, time_min: 1.008}
    - {cost_kg: 1598.06, distance_nm: 137.76, fuel_kg: 1598.06, phase: climb_ias, time_min: 20.61}
    - {cost_kg: 160.14, distance_nm: 18.65, fuel_kg: 160.14, phase: climb_mach, time_min: 2.464}
    - {cost_kg: 782.4, distance_nm: 120.95, fuel_kg: 782.4, phase: cruise, time_min: 15.902}
    - {cost_kg: 163.56, distance_nm: 20.17, fuel_kg: 163.56, phase: step_climb, time_min: 2.673}
    - {cost_kg: 1739.23, distance_nm: 279.83, fuel_kg: 1739.23, phase: cruise, time_min: 36.748}
    - {cost_kg: 180.95, distance_nm: 23.95, fuel_kg: 180.95, phase: step_climb, time_min: 3.153}
    - {cost_kg: 1413.99, distance_nm: 238.81, fuel_kg: 1413.99, phase: cruise, time_min: 31.04}
    - {cost_kg: 15.6, distance_nm: 12.94, fuel_kg: 15.6, phase: descent_mach, time_min: 1.671}
    - {cost_kg: 134.76, distance_nm: 83.8, fuel_kg: 134.76, phase: descent_ias, time_min: 12.785}
    - {cost_kg: 12.09, distance_nm: 5.22, fuel_kg: 12.09, phase: deceleration, time_min: 0.993}
    - {cost_kg: 95.09, distance_nm: 33.71, fuel_kg: 95.09, phase: descent_ias_250, time_min: 7.24}
    totals:
      cost_kg: 6823.81
      distance_nm: 998.43
      fuel_kg: 6823.81
      time_min: 140.153
      toc_nm: 179.05
      tod_nm: 862.76
  b752-kewr-klas.yaml:
    aircraft: B752
    phases:
    - {cost_kg: 605.79, distance_nm: 16.58, fuel_kg: 603.97, phase: climb_ias_250, time_min: 3.642}
    - {cost_kg: 188.11, distance_nm: 6.91, fuel_kg: 187.46, phase: acceleration, time_min: 1.3}
    - {cost_kg: 2426.37, distance_nm: 143.99, fuel_kg: 2415.9, phase: climb_ias, time_min: 20.931}
    - {cost_kg: 771.83, distance_nm: 60.45, fuel_kg: 767.84, phase: climb_mach, time_min: 7.971}
    - {cost_kg: 5724.26, distance_nm: 572.07, fuel_kg: 5687.04, phase: cruise, time_min: 74.434}
    - {cost_kg: 284.44, distance_nm: 24.25, fuel_kg: 282.82, phase: step_climb, time_min: 3.248}
    - {cost_kg: 9246.03, distance_nm: 1000.3, fuel_kg: 9180.63, phase: cruise, time_min: 130.8}
    - {cost_kg: 31.19, distance_nm: 14.6, fuel_kg: 30.22, phase: descent_mach, time_min: 1.939}
    - {cost_kg: 171.3, distance_nm: 61.59, fuel_kg: 166.57, phase: descent_ias, time_min: 9.457}
    - {cost_kg: 22.1, distance_nm: 5.55, fuel_kg: 21.57, phase: deceleration, time_min: 1.065}
    - {cost_kg: 143.22, distance_nm: 29.05, fuel_kg: 140.02, phase: descent_ias_250, time_min: 6.406}
    totals:
      cost_kg: 19614.64
      distance_nm: 1935.34
      fuel_kg: 19484.04
      time_min: 261.193
      toc_nm: 227.93
      tod_nm: 1824.55
  b77w-omdb-egll.yaml:
    aircraft: B77W
    phases:
    - {cost_kg: 1431.82, distance_nm: 16.07, fuel_kg: 1428.96, phase: climb_ias_250, time_min: 3.438}
    - {cost_kg: 571.17, distance_nm: 8.87, fuel_kg: 569.84, phase: acceleration, time_min: 1.594}
    - {cost_kg: 6792.38, distance_nm: 181.24, fuel_kg: 6772.11, phase: climb_ias, time_min: 24.321}
    - {cost_kg: 724.0, distance_nm: 25.14, fuel_kg: 721.49, phase: climb_mach, time_min: 3.021}
    - {cost_kg: 13650.99, distance_nm: 568.68, fuel_kg: 13594.24, phase: cruise, time_min: 68.096}
    - {cost_kg: 652.59, distance_nm: 23.54, fuel_kg: 650.19, phase: step_climb, time_min: 2.877}
    - {cost_kg: 22155.76, distance_nm: 976.46, fuel_kg: 22056.36, phase: cruise, time_min: 119.273}
    - {cost_kg: 558.39, distance_nm: 20.94, fuel_kg: 556.21, phase: step_climb, time_min: 2.613}
    - {cost_kg: 21933.86, distance_nm: 1042.39, fuel_kg: 21826.17, phase: cruise, time_min: 129.221}
    - {cost_kg: 49.73, distance_nm: 10.2, fuel_kg: 48.67, phase: descent_mach, time_min: 1.277}
    - {cost_kg: 399.53, distance_nm: 63.02, fuel_kg: 391.83, phase: descent_ias, time_min: 9.245}
    - {cost_kg: 63.89, distance_nm: 6.84, fuel_kg: 62.82, phase: deceleration, time_min: 1.288}
    - {cost_kg: 340.25, distance_nm: 28.86, fuel_kg: 334.94, phase: descent_ias_250, time_min: 6.365}
    totals:
      cost_kg: 69324.36
      distance_nm: 2972.26
      fuel_kg: 69013.84
      time_min: 372.627
      toc_nm: 231.32
      tod_nm: 2863.33
  b789-ksfo-phnl.yaml:
    aircraft: B789
    phases:
    - {cost_kg: 799.81, distance_nm: 14.97, fuel_kg: 797.89, phase: climb_ias_250, time_min: 3.288}
    - {cost_kg: 251.89, distance_nm: 6.33, fuel_kg: 251.2, phase: acceleration, time_min: 1.191}
    - {cost_kg: 4556.84, distance_nm: 204.17, fuel_kg: 4540.28, phase: climb_ias, time_min: 28.394}
    - {cost_kg: 1215.06, distance_nm: 76.81, fuel_kg: 1209.51, phase: climb_mach, time_min: 9.52}
    - {cost_kg: 22280.02, distance_nm: 1676.29, fuel_kg: 22159.68, phase: cruise, time_min: 206.299}
    - {cost_kg: 24.14, distance_nm: 8.65, fuel_kg: 23.52, phase: descent_mach, time_min: 1.072}
    - {cost_kg: 226.06, distance_nm: 62.27, fuel_kg: 220.76, phase: descent_ias, time_min: 9.088}
    - {cost_kg: 35.28, distance_nm: 6.57, fuel_kg: 34.55, phase: deceleration, time_min: 1.237}
    - {cost_kg: 189.5, distance_nm: 28.03, fuel_kg: 185.9, phase: descent_ias_250, time_min: 6.18}
    totals:
      cost_kg: 29578.6
      distance_nm: 2084.09
      fuel_kg: 29423.27
      time_min: 266.268
      toc_nm: 302.28
      tod_nm: 1978.57
  e190-cyul-cyvr-4.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 249.86, distance_nm: 15.62, fuel_kg: 249.86, phase: climb_ias_250, time_min: 3.433}
    - {cost_kg: 59.96, distance_nm: 4.83, fuel_kg: 59.96, phase: acceleration, time_min: 0.926}
    - {cost_kg: 889.85, distance_nm: 108.87, fuel_kg: 889.85, phase: climb_ias, time_min: 16.418}
    - {cost_kg: 241.4, distance_nm: 38.68, fuel_kg: 241.4, phase: climb_mach, time_min: 5.236}
    - {cost_kg: 7589.82, distance_nm: 1711.46, fuel_kg: 7589.82, phase: cruise, time_min: 228.394}
    - {cost_kg: 11.6, distance_nm: 10.32, fuel_kg: 11.6, phase: descent_mach, time_min: 1.365}
    - {cost_kg: 95.83, distance_nm: 65.86, fuel_kg: 95.83, phase: descent_ias, time_min: 10.112}
    - {cost_kg: 12.51, distance_nm: 6.03, fuel_kg: 12.51, phase: deceleration, time_min: 1.157}
    - {cost_kg: 82.47, distance_nm: 32.22, fuel_kg: 82.47, phase: descent_ias_250, time_min: 7.105}
    totals:
      cost_kg: 9233.3
      distance_nm: 1993.88
      fuel_kg: 9233.3
      time_min: 274.147
      toc_nm: 168.0
      tod_nm: 1879.46
  e190-cyul-cyvr-5.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 241.66, distance_nm: 15.09, fuel_kg: 241.66, phase: climb_ias_250, time_min: 3.315}
    - {cost_kg: 75.09, distance_nm: 6.23, fuel_kg: 75.09, phase: acceleration, time_min: 1.172}
    - {cost_kg: 891.58, distance_nm: 113.49, fuel_kg: 891.58, phase: climb_ias, time_min: 16.597}
    - {cost_kg: 354.39, distance_nm: 59.71, fuel_kg: 354.39, phase: climb_mach, time_min: 7.91}
    - {cost_kg: 7122.73, distance_nm: 1682.69, fuel_kg: 7122.73, phase: cruise, time_min: 220.028}
    - {cost_kg: 17.38, distance_nm: 15.87, fuel_kg: 17.38, phase: descent_mach, time_min: 2.055}
    - {cost_kg: 86.16, distance_nm: 61.29, fuel_kg: 86.16, phase: descent_ias, time_min: 9.116}
    - {cost_kg: 15.09, distance_nm: 7.43, fuel_kg: 15.09, phase: deceleration, time_min: 1.398}
    - {cost_kg: 82.16, distance_nm: 32.1, fuel_kg: 82.16, phase: descent_ias_250, time_min: 7.078}
    totals:
      cost_kg: 8886.24
      distance_nm: 1993.88
      fuel_kg: 8886.24
      time_min: 268.669
      toc_nm: 194.51
      tod_nm: 1877.2
  e190-cyul-cyvr-field.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 231.66, distance_nm: 14.59, fuel_kg: 231.66, phase: climb_ias_250, time_min: 3.172}
    - {cost_kg: 56.85, distance_nm: 4.63, fuel_kg: 56.85, phase: acceleration, time_min: 0.878}
    - {cost_kg: 809.5, distance_nm: 94.25, fuel_kg: 809.5, phase: climb_ias, time_min: 14.897}
    - {cost_kg: 212.38, distance_nm: 27.08, fuel_kg: 212.38, phase: climb_mach, time_min: 4.604}
    - {cost_kg: 9331.7, distance_nm: 1748.73, fuel_kg: 9331.7, phase: cruise, time_min: 291.098}
    - {cost_kg: 10.89, distance_nm: 7.81, fuel_kg: 10.89, phase: descent_mach, time_min: 1.28}
    - {cost_kg: 89.73, distance_nm: 59.43, fuel_kg: 89.73, phase: descent_ias, time_min: 9.467}
    - {cost_kg: 12.12, distance_nm: 5.91, fuel_kg: 12.12, phase: deceleration, time_min: 1.121}
    - {cost_kg: 79.71, distance_nm: 31.47, fuel_kg: 79.71, phase: descent_ias_250, time_min: 6.866}
    totals:
      cost_kg: 10834.53
      distance_nm: 1993.9
      fuel_kg: 10834.53
      time_min: 333.383
      toc_nm: 140.56
      tod_nm: 1889.29
  e190-cyul-cyvr-headwind.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 249.86, distance_nm: 12.19, fuel_kg: 249.86, phase: climb_ias_250, time_min: 3.433}
    - {cost_kg: 59.96, distance_nm: 3.9, fuel_kg: 59.96, phase: acceleration, time_min: 0.926}
    - {cost_kg: 889.85, distance_nm: 92.45, fuel_kg: 889.85, phase: climb_ias, time_min: 16.418}
    - {cost_kg: 241.4, distance_nm: 33.44, fuel_kg: 241.4, phase: climb_mach, time_min: 5.236}
    - {cost_kg: 8921.54, distance_nm: 1758.81, fuel_kg: 8921.54, phase: cruise, time_min: 270.86}
    - {cost_kg: 11.4, distance_nm: 8.8, fuel_kg: 11.4, phase: descent_mach, time_min: 1.341}
    - {cost_kg: 93.9, distance_nm: 54.62, fuel_kg: 93.9, phase: descent_ias, time_min: 9.907}
    - {cost_kg: 12.32, distance_nm: 4.8, fuel_kg: 12.32, phase: deceleration, time_min: 1.139}
    - {cost_kg: 81.75, distance_nm: 24.89, fuel_kg: 81.75, phase: descent_ias_250, time_min: 7.043}
    totals:
      cost_kg: 10561.96
      distance_nm: 1993.9
      fuel_kg: 10561.96
      time_min: 316.303
      toc_nm: 141.98
      tod_nm: 1900.8
  e190-klax-kmsp-1.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 225.96, distance_nm: 14.06, fuel_kg: 225.96, phase: climb_ias_250, time_min: 3.091}
    - {cost_kg: 54.2, distance_nm: 4.36, fuel_kg: 54.2, phase: acceleration, time_min: 0.837}
    - {cost_kg: 780.98, distance_nm: 95.06, fuel_kg: 780.98, phase: climb_ias, time_min: 14.355}
    - {cost_kg: 203.47, distance_nm: 32.58, fuel_kg: 203.47, phase: climb_mach, time_min: 4.411}
    - {cost_kg: 4676.45, distance_nm: 1073.56, fuel_kg: 4676.45, phase: cruise, time_min: 143.267}
    - {cost_kg: 11.62, distance_nm: 10.33, fuel_kg: 11.62, phase: descent_mach, time_min: 1.367}
    - {cost_kg: 95.95, distance_nm: 65.94, fuel_kg: 95.95, phase: descent_ias, time_min: 10.124}
    - {cost_kg: 12.52, distance_nm: 6.04, fuel_kg: 12.52, phase: deceleration, time_min: 1.158}
    - {cost_kg: 82.5, distance_nm: 32.23, fuel_kg: 82.5, phase: descent_ias_250, time_min: 7.108}
    totals:
      cost_kg: 6143.65
      distance_nm: 1334.18
      fuel_kg: 6143.65
      time_min: 185.717
      toc_nm: 146.07
      tod_nm: 1219.64
  e190-klax-kmsp-2.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 211.11, distance_nm: 13.1, fuel_kg: 211.11, phase: climb_ias_250, time_min: 2.878}
    - {cost_kg: 36.86, distance_nm: 2.88, fuel_kg: 36.86, phase: acceleration, time_min: 0.564}
    - {cost_kg: 755.26, distance_nm: 90.01, fuel_kg: 755.26, phase: climb_ias, time_min: 13.866}
    - {cost_kg: 208.94, distance_nm: 34.61, fuel_kg: 208.94, phase: climb_mach, time_min: 4.723}
    - {cost_kg: 4435.79, distance_nm: 1072.7, fuel_kg: 4435.79, phase: cruise, time_min: 143.863}
    - {cost_kg: 13.23, distance_nm: 11.78, fuel_kg: 13.23, phase: descent_mach, time_min: 1.569}
    - {cost_kg: 108.13, distance_nm: 72.77, fuel_kg: 108.13, phase: descent_ias, time_min: 11.437}
    - {cost_kg: 9.48, distance_nm: 4.48, fuel_kg: 9.48, phase: deceleration, time_min: 0.875}
    - {cost_kg: 81.57, distance_nm: 31.86, fuel_kg: 81.57, phase: descent_ias_250, time_min: 7.027}
    totals:
      cost_kg: 5860.37
      distance_nm: 1334.18
      fuel_kg: 5860.37
      time_min: 186.802
      toc_nm: 140.6
      tod_nm: 1213.29
  e190-klax-kmsp-3.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 249.86, distance_nm: 15.62, fuel_kg: 249.86, phase: climb_ias_250, time_min: 3.433}
    - {cost_kg: 28.26, distance_nm: 2.15, fuel_kg: 28.26, phase: acceleration, time_min: 0.428}
    - {cost_kg: 848.81, distance_nm: 95.49, fuel_kg: 848.81, phase: climb_ias, time_min: 15.367}
    - {cost_kg: 115.15, distance_nm: 17.05, fuel_kg: 115.15, phase: climb_mach, time_min: 2.428}
    - {cost_kg: 5119.95, distance_nm: 1087.6, fuel_kg: 5119.95, phase: cruise, time_min: 151.619}
    - {cost_kg: 4.79, distance_nm: 4.03, fuel_kg: 4.79, phase: descent_mach, time_min: 0.561}
    - {cost_kg: 119.65, distance_nm: 76.48, fuel_kg: 119.65, phase: descent_ias, time_min: 12.556}
    - {cost_kg: 6.75, distance_nm: 3.12, fuel_kg: 6.75, phase: deceleration, time_min: 0.622}
    - {cost_kg: 83.51, distance_nm: 32.63, fuel_kg: 83.51, phase: descent_ias_250, time_min: 7.195}
    totals:
      cost_kg: 6576.72
      distance_nm: 1334.17
      fuel_kg: 6576.72
      time_min: 194.208
      toc_nm: 130.3
      tod_nm: 1217.9
