# vnav check baseline: the figures of the flight plans beside it, keyed by file name.
# Rewrite it with `vnav check PLAN... --baseline FILE --update`, and review the diff.
format: vnav-baseline/1
plans:
  a20n-eddf-lppt.yaml:
    aircraft: A20N
    phases:
    - {cost_kg: 219.43, distance_nm: 13.63, fuel_kg: 218.17, phase: climb_ias_250, time_min: 3.018}
    - {cost_kg: 63.24, distance_nm: 5.31, fuel_kg: 62.82, phase: acceleration, time_min: 1.007}
    - {cost_kg: 647.79, distance_nm: 84.82, fuel_kg: 642.55, phase: climb_ias, time_min: 12.565}
    - {cost_kg: 168.82, distance_nm: 29.87, fuel_kg: 167.16, phase: climb_mach, time_min: 3.973}
    - {cost_kg: 969.06, distance_nm: 266.36, fuel_kg: 954.12, phase: cruise, time_min: 35.875}
    - {cost_kg: 68.38, distance_nm: 13.16, fuel_kg: 67.64, phase: step_climb, time_min: 1.779}
    - {cost_kg: 1614.87, distance_nm: 456.05, fuel_kg: 1589.15, phase: cruise, time_min: 61.735}
    - {cost_kg: 21.92, distance_nm: 23.31, fuel_kg: 20.62, phase: descent_mach, time_min: 3.114}
    - {cost_kg: 84.93, distance_nm: 72.18, fuel_kg: 80.37, phase: descent_ias, time_min: 10.932}
    - {cost_kg: 14.93, distance_nm: 9.04, fuel_kg: 14.22, phase: deceleration, time_min: 1.714}
    - {cost_kg: 79.06, distance_nm: 38.12, fuel_kg: 75.53, phase: descent_ias_250, time_min: 8.469}
    totals:
      cost_kg: 3952.41
      distance_nm: 1011.85
      fuel_kg: 3892.34
      time_min: 144.183
      toc_nm: 133.64
      tod_nm: 869.21
  a319-egll-lirf.yaml:
    aircraft: A319
    phases:
    - {cost_kg: 325.01, distance_nm: 15.41, fuel_kg: 323.89, phase: climb_ias_250, time_min: 3.355}
    - {cost_kg: 106.35, distance_nm: 6.61, fuel_kg: 105.94, phase: acceleration, time_min: 1.233}
    - {cost_kg: 1284.69, distance_nm: 126.72, fuel_kg: 1278.58, phase: climb_ias, time_min: 18.307}
    - {cost_kg: 489.75, distance_nm: 66.42, fuel_kg: 486.85, phase: climb_mach, time_min: 8.7}
    - {cost_kg: 2328.72, distance_nm: 443.21, fuel_kg: 2309.14, phase: cruise, time_min: 58.766}
    - {cost_kg: 17.69, distance_nm: 16.16, fuel_kg: 16.99, phase: descent_mach, time_min: 2.122}
    - {cost_kg: 96.61, distance_nm: 67.67, fuel_kg: 93.19, phase: descent_ias, time_min: 10.283}
    - {cost_kg: 12.76, distance_nm: 6.22, fuel_kg: 12.36, phase: deceleration, time_min: 1.182}
    - {cost_kg: 82.04, distance_nm: 32.18, fuel_kg: 79.69, phase: descent_ias_250, time_min: 7.034}
    totals:
      cost_kg: 4743.62
      distance_nm: 780.6
      fuel_kg: 4706.63
      time_min: 110.982
      toc_nm: 215.16
      tod_nm: 658.37
  a320-lfpg-lemd-fuel-plan.yaml:
    aircraft: A320
    fuel_plan:
      alternate_kg: 2315.57
      block_kg: 8741.34
      contingency_kg: 216.35
      extra_kg: 500.0
      final_reserve_kg: 1215.62
      lw_kg: 64247.54
      taxi_kg: 166.9
      tow_kg: 68574.44
      trip_kg: 4326.9
    phases:
    - {cost_kg: 370.36, distance_nm: 16.47, fuel_kg: 370.36, phase: climb_ias_250, time_min: 3.62}
    - {cost_kg: 112.66, distance_nm: 6.68, fuel_kg: 112.66, phase: acceleration, time_min: 1.256}
    - {cost_kg: 1317.2, distance_nm: 122.79, fuel_kg: 1317.2, phase: climb_ias, time_min: 17.949}
    - {cost_kg: 451.02, distance_nm: 56.28, fuel_kg: 451.02, phase: climb_mach, time_min: 7.439}
    - {cost_kg: 1429.48, distance_nm: 238.4, fuel_kg: 1429.48, phase: cruise, time_min: 31.959}
    - {cost_kg: 28.65, distance_nm: 19.06, fuel_kg: 28.65, phase: descent_mach, time_min: 2.518}
    - {cost_kg: 131.27, distance_nm: 68.74, fuel_kg: 131.27, phase: descent_ias, time_min: 10.326}
    - {cost_kg: 23.77, distance_nm: 8.74, fuel_kg: 23.77, phase: deceleration, time_min: 1.645}
    - {cost_kg: 125.43, distance_nm: 36.49, fuel_kg: 125.43, phase: descent_ias_250, time_min: 8.048}
    totals:
      cost_kg: 3989.85
      distance_nm: 573.66
      fuel_kg: 3989.85
      time_min: 84.76
      toc_nm: 202.22
      tod_nm: 440.62
  a320-lfpg-lemd-steps.yaml:
    aircraft: A320
    phases:
    - {cost_kg: 379.85, distance_nm: 17.19, fuel_kg: 378.01, phase: climb_ias_250, time_min: 3.698}
    - {cost_kg: 120.97, distance_nm: 7.29, fuel_kg: 120.3, phase: acceleration, time_min: 1.342}
    - {cost_kg: 1376.57, distance_nm: 130.9, fuel_kg: 1367.24, phase: climb_ias, time_min: 18.663}
    - {cost_kg: 395.53, distance_nm: 49.68, fuel_kg: 392.34, phase: climb_mach, time_min: 6.381}
    - {cost_kg: 273.26, distance_nm: 44.94, fuel_kg: 270.35, phase: cruise, time_min: 5.839}
    - {cost_kg: 178.81, distance_nm: 24.35, fuel_kg: 177.22, phase: step_climb, time_min: 3.175}
    - {cost_kg: 941.88, distance_nm: 158.0, fuel_kg: 931.56, phase: cruise, time_min: 20.626}
    - {cost_kg: 27.69, distance_nm: 18.12, fuel_kg: 26.52, phase: descent_mach, time_min: 2.344}
    - {cost_kg: 156.38, distance_nm: 79.14, fuel_kg: 150.44, phase: descent_ias, time_min: 11.868}
    - {cost_kg: 20.75, distance_nm: 7.39, fuel_kg: 20.06, phase: deceleration, time_min: 1.386}
    - {cost_kg: 127.28, distance_nm: 36.65, fuel_kg: 123.33, phase: descent_ias_250, time_min: 7.913}
    totals:
      cost_kg: 3998.98
      distance_nm: 573.65
      fuel_kg: 3957.36
      time_min: 83.235
      toc_nm: 205.06
      tod_nm: 432.34
  a321-kjfk-klax.yaml:
    aircraft: A321
    phases:
    - {cost_kg: 547.94, distance_nm: 21.53, fuel_kg: 545.55, phase: climb_ias_250, time_min: 4.772}
    - {cost_kg: 163.29, distance_nm: 8.54, fuel_kg: 162.48, phase: acceleration, time_min: 1.622}
    - {cost_kg: 2232.51, distance_nm: 189.44, fuel_kg: 2218.64, phase: climb_ias, time_min: 27.728}
    - {cost_kg: 498.39, distance_nm: 53.95, fuel_kg: 494.82, phase: climb_mach, time_min: 7.138}
    - {cost_kg: 4830.11, distance_nm: 626.54, fuel_kg: 4788.48, phase: cruise, time_min: 83.253}
    - {cost_kg: 251.02, distance_nm: 28.78, fuel_kg: 249.1, phase: step_climb, time_min: 3.829}
    - {cost_kg: 7795.8, distance_nm: 1095.98, fuel_kg: 7723.25, phase: cruise, time_min: 145.117}
    - {cost_kg: 18.35, distance_nm: 11.16, fuel_kg: 17.62, phase: descent_mach, time_min: 1.451}
    - {cost_kg: 157.6, distance_nm: 74.19, fuel_kg: 151.99, phase: descent_ias, time_min: 11.217}
    - {cost_kg: 20.43, distance_nm: 6.77, fuel_kg: 19.79, phase: deceleration, time_min: 1.28}
    - {cost_kg: 125.61, distance_nm: 33.67, fuel_kg: 121.95, phase: descent_ias_250, time_min: 7.32}
    totals:
      cost_kg: 16641.04
      distance_nm: 2150.54
      fuel_kg: 16493.68
      time_min: 294.726
      toc_nm: 273.46
      tod_nm: 2024.76
  a333-cyul-cyyz-1.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 825.55, distance_nm: 15.21, fuel_kg: 825.55, phase: climb_ias_250, time_min: 3.341}
    - {cost_kg: 190.7, distance_nm: 4.9, fuel_kg: 190.7, phase: acceleration, time_min: 0.94}
    - {cost_kg: 2803.13, distance_nm: 123.69, fuel_kg: 2803.13, phase: climb_ias, time_min: 18.649}
    - {cost_kg: 530.63, distance_nm: 40.58, fuel_kg: 530.63, phase: cruise, time_min: 5.474}
    - {cost_kg: 150.13, distance_nm: 55.64, fuel_kg: 150.13, phase: descent_ias, time_min: 8.659}
    - {cost_kg: 20.99, distance_nm: 5.52, fuel_kg: 20.99, phase: deceleration, time_min: 1.058}
    - {cost_kg: 136.89, distance_nm: 28.9, fuel_kg: 136.89, phase: descent_ias_250, time_min: 6.373}
    totals:
      cost_kg: 4658.02
      distance_nm: 274.43
      fuel_kg: 4658.02
      time_min: 44.495
      toc_nm: 143.8
      tod_nm: 184.38
  a333-cyul-cyyz-2.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 971.6, distance_nm: 18.1, fuel_kg: 971.6, phase: climb_ias_250, time_min: 3.975}
    - {cost_kg: 294.33, distance_nm: 7.84, fuel_kg: 294.33, phase: acceleration, time_min: 1.475}
    - {cost_kg: 3410.64, distance_nm: 152.5, fuel_kg: 3410.64, phase: climb_ias, time_min: 22.634}
    - {cost_kg: 137.04, distance_nm: 9.45, fuel_kg: 137.04, phase: cruise, time_min: 1.275}
    - {cost_kg: 133.03, distance_nm: 49.97, fuel_kg: 133.03, phase: descent_ias, time_min: 7.631}
    - {cost_kg: 26.6, distance_nm: 7.14, fuel_kg: 26.6, phase: deceleration, time_min: 1.344}
    - {cost_kg: 139.33, distance_nm: 29.42, fuel_kg: 139.33, phase: descent_ias_250, time_min: 6.487}
    totals:
      cost_kg: 5112.58
      distance_nm: 274.43
      fuel_kg: 5112.58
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
    - {cost_kg: 3878.61, distance_nm: 191.4, fuel_kg: 3878.61, phase: climb_ias, time_min: 27.292}
    - {cost_kg: 868.72, distance_nm: 59.59, fuel_kg: 868.72, phase: climb_mach, time_min: 7.68}
    - {cost_kg: 10991.16, distance_nm: 958.07, fuel_kg: 10991.16, phase: cruise, time_min: 121.618}
    - {cost_kg: 13.15, distance_nm: 6.86, fuel_kg: 13.15, phase: descent_mach, time_min: 0.864}
    - {cost_kg: 151.09, distance_nm: 60.18, fuel_kg: 151.09, phase: descent_ias, time_min: 8.864}
    - {cost_kg: 25.05, distance_nm: 6.72, fuel_kg: 25.05, phase: deceleration, time_min: 1.265}
    - {cost_kg: 135.32, distance_nm: 28.57, fuel_kg: 135.32, phase: descent_ias_250, time_min: 6.3}
    totals:
      cost_kg: 17182.14
      distance_nm: 1334.17
      fuel_kg: 17182.14
      time_min: 178.671
      toc_nm: 273.77
      tod_nm: 1231.84
  a333-klax-kmsp-5.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 933.03, distance_nm: 17.33, fuel_kg: 933.03, phase: climb_ias_250, time_min: 3.807}
    - {cost_kg: 281.76, distance_nm: 7.5, fuel_kg: 281.76, phase: acceleration, time_min: 1.412}
    - {cost_kg: 4507.91, distance_nm: 224.99, fuel_kg: 4507.91, phase: climb_ias, time_min: 31.975}
    - {cost_kg: 571.75, distance_nm: 38.01, fuel_kg: 571.75, phase: climb_mach, time_min: 4.876}
    - {cost_kg: 11620.18, distance_nm: 944.13, fuel_kg: 11620.18, phase: cruise, time_min: 121.747}
    - {cost_kg: 3.84, distance_nm: 1.95, fuel_kg: 3.84, phase: descent_mach, time_min: 0.251}
    - {cost_kg: 170.92, distance_nm: 65.78, fuel_kg: 170.92, phase: descent_ias, time_min: 10.0}
    - {cost_kg: 21.05, distance_nm: 5.53, fuel_kg: 21.05, phase: deceleration, time_min: 1.061}
    - {cost_kg: 137.09, distance_nm: 28.95, fuel_kg: 137.09, phase: descent_ias_250, time_min: 6.383}
    totals:
      cost_kg: 18247.51
      distance_nm: 1334.18
      fuel_kg: 18247.51
      time_min: 181.511
      toc_nm: 287.84
      tod_nm: 1231.97
  a333-klax-kmsp-jetstream.yaml:
    aircraft: A333
    phases:
    - {cost_kg: 860.08, distance_nm: 17.26, fuel_kg: 860.08, phase: climb_ias_250, time_min: 3.491}
    - {cost_kg: 258.95, distance_nm: 7.58, fuel_kg: 258.95, phase: acceleration, time_min: 1.298}
    - {cost_kg: 3878.61, distance_nm: 218.63, fuel_kg: 3878.61, phase: climb_ias, time_min: 27.292}
    - {cost_kg: 868.72, distance_nm: 70.11, fuel_kg: 868.72, phase: climb_mach, time_min: 7.68}
    - {cost_kg: 8690.55, distance_nm: 903.79, fuel_kg: 8690.55, phase: cruise, time_min: 95.779}
    - {cost_kg: 13.26, distance_nm: 8.3, fuel_kg: 13.26, phase: descent_mach, time_min: 0.871}
    - {cost_kg: 152.39, distance_nm: 69.86, fuel_kg: 152.39, phase: descent_ias, time_min: 8.941}
    - {cost_kg: 25.21, distance_nm: 7.48, fuel_kg: 25.21, phase: deceleration, time_min: 1.273}
    - {cost_kg: 135.84, distance_nm: 31.17, fuel_kg: 135.84, phase: descent_ias_250, time_min: 6.324}
    totals:
      cost_kg: 14883.61
      distance_nm: 1334.18
      fuel_kg: 14883.61
      time_min: 152.948
      toc_nm: 313.58
      tod_nm: 1217.37
  a359-lfpg-kjfk.yaml:
    aircraft: A359
    phases:
    - {cost_kg: 812.86, distance_nm: 14.19, fuel_kg: 810.76, phase: climb_ias_250, time_min: 3.152}
    - {cost_kg: 257.65, distance_nm: 6.05, fuel_kg: 256.88, phase: acceleration, time_min: 1.152}
    - {cost_kg: 4778.09, distance_nm: 195.48, fuel_kg: 4759.53, phase: climb_ias, time_min: 27.837}
    - {cost_kg: 902.88, distance_nm: 49.59, fuel_kg: 898.66, phase: climb_mach, time_min: 6.337}
    - {cost_kg: 14637.75, distance_nm: 934.68, fuel_kg: 14560.37, phase: cruise, time_min: 116.064}
    - {cost_kg: 466.27, distance_nm: 27.35, fuel_kg: 463.91, phase: step_climb, time_min: 3.534}
    - {cost_kg: 26194.5, distance_nm: 1841.96, fuel_kg: 26041.24, phase: cruise, time_min: 229.892}
    - {cost_kg: 22.08, distance_nm: 7.35, fuel_kg: 21.46, phase: descent_mach, time_min: 0.923}
    - {cost_kg: 201.5, distance_nm: 51.65, fuel_kg: 196.41, phase: descent_ias, time_min: 7.631}
    - {cost_kg: 31.45, distance_nm: 5.46, fuel_kg: 30.75, phase: deceleration, time_min: 1.038}
    - {cost_kg: 178.13, distance_nm: 24.56, fuel_kg: 174.48, phase: descent_ias_250, time_min: 5.476}
    totals:
      cost_kg: 48483.15
      distance_nm: 3158.32
      fuel_kg: 48214.45
      time_min: 403.036
      toc_nm: 265.32
      tod_nm: 3069.31
  b38m-ltfm-omdb.yaml:
    aircraft: B38M
    phases:
    - {cost_kg: 321.08, distance_nm: 18.92, fuel_kg: 320.06, phase: climb_ias_250, time_min: 4.068}
    - {cost_kg: 80.83, distance_nm: 6.17, fuel_kg: 80.54, phase: acceleration, time_min: 1.158}
    - {cost_kg: 1401.72, distance_nm: 176.28, fuel_kg: 1395.36, phase: climb_ias, time_min: 25.431}
    - {cost_kg: 329.91, distance_nm: 55.87, fuel_kg: 328.11, phase: climb_mach, time_min: 7.2}
    - {cost_kg: 6020.75, distance_nm: 1258.95, fuel_kg: 5980.37, phase: cruise, time_min: 161.511}
    - {cost_kg: 6.4, distance_nm: 6.58, fuel_kg: 6.19, phase: descent_mach, time_min: 0.85}
    - {cost_kg: 98.76, distance_nm: 77.23, fuel_kg: 95.8, phase: descent_ias, time_min: 11.843}
    - {cost_kg: 8.64, distance_nm: 4.75, fuel_kg: 8.42, phase: deceleration, time_min: 0.91}
    - {cost_kg: 68.57, distance_nm: 31.19, fuel_kg: 66.89, phase: descent_ias_250, time_min: 6.732}
    totals:
      cost_kg: 8336.66
      distance_nm: 1635.95
      fuel_kg: 8281.74
      time_min: 219.703
      toc_nm: 257.24
      tod_nm: 1516.19
  b738-kjfk-kmia-steps.yaml:
    aircraft: B738
    phases:
    - {cost_kg: 428.78, distance_nm: 17.44, fuel_kg: 428.78, phase: climb_ias_250, time_min: 3.866}
    - {cost_kg: 99.15, distance_nm: 5.21, fuel_kg: 99.15, phase: acceleration, time_min: 1.008}
    - {cost_kg: 1598.98, distance_nm: 137.86, fuel_kg: 1598.98, phase: climb_ias, time_min: 20.624}
    - {cost_kg: 162.99, distance_nm: 18.98, fuel_kg: 162.99, phase: climb_mach, time_min: 2.508}
    - {cost_kg: 786.32, distance_nm: 120.51, fuel_kg: 786.32, phase: cruise, time_min: 15.844}
    - {cost_kg: 168.3, distance_nm: 20.75, fuel_kg: 168.3, phase: step_climb, time_min: 2.75}
    - {cost_kg: 1755.32, distance_nm: 279.25, fuel_kg: 1755.32, phase: cruise, time_min: 36.671}
    - {cost_kg: 188.75, distance_nm: 24.98, fuel_kg: 188.75, phase: step_climb, time_min: 3.289}
    - {cost_kg: 1429.05, distance_nm: 237.9, fuel_kg: 1429.05, phase: cruise, time_min: 30.921}
    - {cost_kg: 15.48, distance_nm: 12.84, fuel_kg: 15.48, phase: descent_mach, time_min: 1.658}
    - {cost_kg: 134.72, distance_nm: 83.77, fuel_kg: 134.72, phase: descent_ias, time_min: 12.781}
    - {cost_kg: 12.09, distance_nm: 5.22, fuel_kg: 12.09, phase: deceleration, time_min: 0.993}
    - {cost_kg: 95.1, distance_nm: 33.72, fuel_kg: 95.1, phase: descent_ias_250, time_min: 7.241}
    totals:
      cost_kg: 6875.03
      distance_nm: 998.43
      fuel_kg: 6875.03
      time_min: 140.154
      toc_nm: 179.49
      tod_nm: 862.88
  b752-kewr-klas.yaml:
    aircraft: B752
    phases:
    - {cost_kg: 605.79, distance_nm: 16.58, fuel_kg: 603.97, phase: climb_ias_250, time_min: 3.642}
    - {cost_kg: 188.11, distance_nm: 6.91, fuel_kg: 187.46, phase: acceleration, time_min: 1.3}
    - {cost_kg: 2428.03, distance_nm: 144.12, fuel_kg: 2417.56, phase: climb_ias, time_min: 20.948}
    - {cost_kg: 786.5, distance_nm: 61.62, fuel_kg: 782.44, phase: climb_mach, time_min: 8.124}
    - {cost_kg: 5800.18, distance_nm: 570.78, fuel_kg: 5763.04, phase: cruise, time_min: 74.266}
    - {cost_kg: 292.13, distance_nm: 24.91, fuel_kg: 290.46, phase: step_climb, time_min: 3.336}
    - {cost_kg: 9382.74, distance_nm: 999.79, fuel_kg: 9317.38, phase: cruise, time_min: 130.733}
    - {cost_kg: 31.08, distance_nm: 14.55, fuel_kg: 30.11, phase: descent_mach, time_min: 1.932}
    - {cost_kg: 171.08, distance_nm: 61.51, fuel_kg: 166.36, phase: descent_ias, time_min: 9.445}
    - {cost_kg: 22.08, distance_nm: 5.55, fuel_kg: 21.55, phase: deceleration, time_min: 1.064}
    - {cost_kg: 143.19, distance_nm: 29.04, fuel_kg: 139.99, phase: descent_ias_250, time_min: 6.404}
    totals:
      cost_kg: 19850.91
      distance_nm: 1935.34
      fuel_kg: 19720.32
      time_min: 261.195
      toc_nm: 229.22
      tod_nm: 1824.69
  b77w-omdb-egll.yaml:
    aircraft: B77W
    phases:
    - {cost_kg: 1431.82, distance_nm: 16.07, fuel_kg: 1428.96, phase: climb_ias_250, time_min: 3.438}
    - {cost_kg: 571.17, distance_nm: 8.87, fuel_kg: 569.84, phase: acceleration, time_min: 1.594}
    - {cost_kg: 6814.65, distance_nm: 181.99, fuel_kg: 6794.3, phase: climb_ias, time_min: 24.411}
    - {cost_kg: 774.18, distance_nm: 26.86, fuel_kg: 771.49, phase: climb_mach, time_min: 3.228}
    - {cost_kg: 13863.1, distance_nm: 566.21, fuel_kg: 13806.6, phase: cruise, time_min: 67.801}
    - {cost_kg: 703.02, distance_nm: 25.35, fuel_kg: 700.44, phase: step_climb, time_min: 3.098}
    - {cost_kg: 22582.16, distance_nm: 974.65, fuel_kg: 22482.94, phase: cruise, time_min: 119.053}
    - {cost_kg: 591.75, distance_nm: 22.19, fuel_kg: 589.44, phase: step_climb, time_min: 2.768}
    - {cost_kg: 22360.49, distance_nm: 1041.47, fuel_kg: 22252.9, phase: cruise, time_min: 129.108}
    - {cost_kg: 49.17, distance_nm: 10.09, fuel_kg: 48.12, phase: descent_mach, time_min: 1.263}
    - {cost_kg: 398.36, distance_nm: 62.83, fuel_kg: 390.68, phase: descent_ias, time_min: 9.217}
    - {cost_kg: 63.78, distance_nm: 6.83, fuel_kg: 62.71, phase: deceleration, time_min: 1.286}
    - {cost_kg: 340.07, distance_nm: 28.85, fuel_kg: 334.77, phase: descent_ias_250, time_min: 6.362}
    totals:
      cost_kg: 70543.72
      distance_nm: 2972.26
      fuel_kg: 70233.2
      time_min: 372.627
      toc_nm: 233.79
      tod_nm: 2863.66
  b789-ksfo-phnl.yaml:
    aircraft: B789
    phases:
    - {cost_kg: 799.81, distance_nm: 14.97, fuel_kg: 797.89, phase: climb_ias_250, time_min: 3.288}
    - {cost_kg: 251.89, distance_nm: 6.33, fuel_kg: 251.2, phase: acceleration, time_min: 1.191}
    - {cost_kg: 4557.03, distance_nm: 204.18, fuel_kg: 4540.47, phase: climb_ias, time_min: 28.395}
    - {cost_kg: 1219.84, distance_nm: 77.12, fuel_kg: 1214.26, phase: climb_mach, time_min: 9.559}
    - {cost_kg: 22300.63, distance_nm: 1675.98, fuel_kg: 22180.31, phase: cruise, time_min: 206.261}
    - {cost_kg: 24.14, distance_nm: 8.65, fuel_kg: 23.51, phase: descent_mach, time_min: 1.072}
    - {cost_kg: 226.04, distance_nm: 62.26, fuel_kg: 220.74, phase: descent_ias, time_min: 9.087}
    - {cost_kg: 35.27, distance_nm: 6.57, fuel_kg: 34.55, phase: deceleration, time_min: 1.236}
    - {cost_kg: 189.5, distance_nm: 28.02, fuel_kg: 185.89, phase: descent_ias_250, time_min: 6.179}
    totals:
      cost_kg: 29604.14
      distance_nm: 2084.09
      fuel_kg: 29448.82
      time_min: 266.268
      toc_nm: 302.6
      tod_nm: 1978.58
  e190-cyul-cyvr-4.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 249.86, distance_nm: 15.62, fuel_kg: 249.86, phase: climb_ias_250, time_min: 3.433}
    - {cost_kg: 59.96, distance_nm: 4.83, fuel_kg: 59.96, phase: acceleration, time_min: 0.926}
    - {cost_kg: 889.91, distance_nm: 108.88, fuel_kg: 889.91, phase: climb_ias, time_min: 16.42}
    - {cost_kg: 242.18, distance_nm: 38.81, fuel_kg: 242.18, phase: climb_mach, time_min: 5.254}
    - {cost_kg: 7627.97, distance_nm: 1711.41, fuel_kg: 7627.97, phase: cruise, time_min: 228.388}
    - {cost_kg: 11.56, distance_nm: 10.28, fuel_kg: 11.56, phase: descent_mach, time_min: 1.36}
    - {cost_kg: 95.78, distance_nm: 65.82, fuel_kg: 95.78, phase: descent_ias, time_min: 10.106}
    - {cost_kg: 12.5, distance_nm: 6.03, fuel_kg: 12.5, phase: deceleration, time_min: 1.157}
    - {cost_kg: 82.45, distance_nm: 32.21, fuel_kg: 82.45, phase: descent_ias_250, time_min: 7.104}
    totals:
      cost_kg: 9272.16
      distance_nm: 1993.88
      fuel_kg: 9272.16
      time_min: 274.145
      toc_nm: 168.13
      tod_nm: 1879.54
  e190-cyul-cyvr-5.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 241.66, distance_nm: 15.09, fuel_kg: 241.66, phase: climb_ias_250, time_min: 3.315}
    - {cost_kg: 75.09, distance_nm: 6.23, fuel_kg: 75.09, phase: acceleration, time_min: 1.172}
    - {cost_kg: 892.1, distance_nm: 113.57, fuel_kg: 892.1, phase: climb_ias, time_min: 16.608}
    - {cost_kg: 361.57, distance_nm: 60.94, fuel_kg: 361.57, phase: climb_mach, time_min: 8.074}
    - {cost_kg: 7254.58, distance_nm: 1681.84, fuel_kg: 7254.58, phase: cruise, time_min: 219.917}
    - {cost_kg: 17.11, distance_nm: 15.62, fuel_kg: 17.11, phase: descent_mach, time_min: 2.022}
    - {cost_kg: 85.93, distance_nm: 61.12, fuel_kg: 85.93, phase: descent_ias, time_min: 9.09}
    - {cost_kg: 15.06, distance_nm: 7.41, fuel_kg: 15.06, phase: deceleration, time_min: 1.395}
    - {cost_kg: 82.07, distance_nm: 32.06, fuel_kg: 82.07, phase: descent_ias_250, time_min: 7.071}
    totals:
      cost_kg: 9025.17
      distance_nm: 1993.88
      fuel_kg: 9025.17
      time_min: 268.665
      toc_nm: 195.83
      tod_nm: 1877.66
  e190-cyul-cyvr-field.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 231.66, distance_nm: 14.59, fuel_kg: 231.66, phase: climb_ias_250, time_min: 3.172}
    - {cost_kg: 56.85, distance_nm: 4.63, fuel_kg: 56.85, phase: acceleration, time_min: 0.878}
    - {cost_kg: 809.53, distance_nm: 94.26, fuel_kg: 809.53, phase: climb_ias, time_min: 14.898}
    - {cost_kg: 212.85, distance_nm: 27.14, fuel_kg: 212.85, phase: climb_mach, time_min: 4.614}
    - {cost_kg: 9368.76, distance_nm: 1748.74, fuel_kg: 9368.76, phase: cruise, time_min: 291.099}
    - {cost_kg: 10.86, distance_nm: 7.78, fuel_kg: 10.86, phase: descent_mach, time_min: 1.277}
    - {cost_kg: 89.67, distance_nm: 59.39, fuel_kg: 89.67, phase: descent_ias, time_min: 9.46}
    - {cost_kg: 12.12, distance_nm: 5.91, fuel_kg: 12.12, phase: deceleration, time_min: 1.121}
    - {cost_kg: 79.68, distance_nm: 31.46, fuel_kg: 79.68, phase: descent_ias_250, time_min: 6.863}
    totals:
      cost_kg: 10871.97
      distance_nm: 1993.9
      fuel_kg: 10871.97
      time_min: 333.382
      toc_nm: 140.62
      tod_nm: 1889.36
  e190-cyul-cyvr-headwind.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 249.86, distance_nm: 12.19, fuel_kg: 249.86, phase: climb_ias_250, time_min: 3.433}
    - {cost_kg: 59.96, distance_nm: 3.9, fuel_kg: 59.96, phase: acceleration, time_min: 0.926}
    - {cost_kg: 889.91, distance_nm: 92.46, fuel_kg: 889.91, phase: climb_ias, time_min: 16.42}
    - {cost_kg: 242.18, distance_nm: 33.55, fuel_kg: 242.18, phase: climb_mach, time_min: 5.254}
    - {cost_kg: 8963.75, distance_nm: 1758.78, fuel_kg: 8963.75, phase: cruise, time_min: 270.855}
    - {cost_kg: 11.36, distance_nm: 8.77, fuel_kg: 11.36, phase: descent_mach, time_min: 1.337}
    - {cost_kg: 93.83, distance_nm: 54.57, fuel_kg: 93.83, phase: descent_ias, time_min: 9.899}
    - {cost_kg: 12.31, distance_nm: 4.8, fuel_kg: 12.31, phase: deceleration, time_min: 1.139}
    - {cost_kg: 81.72, distance_nm: 24.88, fuel_kg: 81.72, phase: descent_ias_250, time_min: 7.04}
    totals:
      cost_kg: 10604.87
      distance_nm: 1993.9
      fuel_kg: 10604.87
      time_min: 316.301
      toc_nm: 142.1
      tod_nm: 1900.88
  e190-klax-kmsp-1.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 225.96, distance_nm: 14.06, fuel_kg: 225.96, phase: climb_ias_250, time_min: 3.091}
    - {cost_kg: 54.2, distance_nm: 4.36, fuel_kg: 54.2, phase: acceleration, time_min: 0.837}
    - {cost_kg: 781.01, distance_nm: 95.07, fuel_kg: 781.01, phase: climb_ias, time_min: 14.355}
    - {cost_kg: 203.84, distance_nm: 32.64, fuel_kg: 203.84, phase: climb_mach, time_min: 4.419}
    - {cost_kg: 4697.89, distance_nm: 1073.56, fuel_kg: 4697.89, phase: cruise, time_min: 143.267}
    - {cost_kg: 11.57, distance_nm: 10.3, fuel_kg: 11.57, phase: descent_mach, time_min: 1.362}
    - {cost_kg: 95.92, distance_nm: 65.91, fuel_kg: 95.92, phase: descent_ias, time_min: 10.121}
    - {cost_kg: 12.51, distance_nm: 6.04, fuel_kg: 12.51, phase: deceleration, time_min: 1.158}
    - {cost_kg: 82.49, distance_nm: 32.23, fuel_kg: 82.49, phase: descent_ias_250, time_min: 7.107}
    totals:
      cost_kg: 6165.4
      distance_nm: 1334.18
      fuel_kg: 6165.4
      time_min: 185.716
      toc_nm: 146.14
      tod_nm: 1219.7
  e190-klax-kmsp-2.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 211.11, distance_nm: 13.1, fuel_kg: 211.11, phase: climb_ias_250, time_min: 2.878}
    - {cost_kg: 36.86, distance_nm: 2.88, fuel_kg: 36.86, phase: acceleration, time_min: 0.564}
    - {cost_kg: 755.28, distance_nm: 90.01, fuel_kg: 755.28, phase: climb_ias, time_min: 13.866}
    - {cost_kg: 209.44, distance_nm: 34.69, fuel_kg: 209.44, phase: climb_mach, time_min: 4.734}
    - {cost_kg: 4460.2, distance_nm: 1072.7, fuel_kg: 4460.2, phase: cruise, time_min: 143.863}
    - {cost_kg: 13.18, distance_nm: 11.72, fuel_kg: 13.18, phase: descent_mach, time_min: 1.563}
    - {cost_kg: 108.09, distance_nm: 72.74, fuel_kg: 108.09, phase: descent_ias, time_min: 11.432}
    - {cost_kg: 9.48, distance_nm: 4.47, fuel_kg: 9.48, phase: deceleration, time_min: 0.875}
    - {cost_kg: 81.55, distance_nm: 31.86, fuel_kg: 81.55, phase: descent_ias_250, time_min: 7.026}
    totals:
      cost_kg: 5885.19
      distance_nm: 1334.18
      fuel_kg: 5885.19
      time_min: 186.801
      toc_nm: 140.68
      tod_nm: 1213.38
  e190-klax-kmsp-3.yaml:
    aircraft: E190
    phases:
    - {cost_kg: 249.86, distance_nm: 15.62, fuel_kg: 249.86, phase: climb_ias_250, time_min: 3.433}
    - {cost_kg: 28.26, distance_nm: 2.15, fuel_kg: 28.26, phase: acceleration, time_min: 0.428}
    - {cost_kg: 848.81, distance_nm: 95.49, fuel_kg: 848.81, phase: climb_ias, time_min: 15.367}
    - {cost_kg: 115.15, distance_nm: 17.05, fuel_kg: 115.15, phase: climb_mach, time_min: 2.428}
    - {cost_kg: 5120.17, distance_nm: 1087.6, fuel_kg: 5120.17, phase: cruise, time_min: 151.619}
    - {cost_kg: 4.79, distance_nm: 4.03, fuel_kg: 4.79, phase: descent_mach, time_min: 0.561}
    - {cost_kg: 119.65, distance_nm: 76.48, fuel_kg: 119.65, phase: descent_ias, time_min: 12.556}
    - {cost_kg: 6.75, distance_nm: 3.12, fuel_kg: 6.75, phase: deceleration, time_min: 0.622}
    - {cost_kg: 83.51, distance_nm: 32.63, fuel_kg: 83.51, phase: descent_ias_250, time_min: 7.195}
    totals:
      cost_kg: 6576.93
      distance_nm: 1334.17
      fuel_kg: 6576.93
      time_min: 194.208
      toc_nm: 130.3
      tod_nm: 1217.9
