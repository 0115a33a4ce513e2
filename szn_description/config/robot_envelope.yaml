# Robot envelope (szn_description.robot_envelope.RobotEnvelope), SI units; produced by the command in "source".
name: mujoco_digit_like
step_duration: 0.4
com_height: 0.95
sagittal_velocity:
- -0.3
- 0.7
sagittal_step:
- -0.10581674140108452
- 0.24690572993586385
sagittal_foot:
- -0.0901822498098618
- 0.16072674407725146
velocity_change: 0.2
heading_change: 0.26
lateral_velocity: 0.2835090138174727
lateral_step: 0.10000000000000002
lateral_velocity_change: 0.1
measured:
  steps_per_row: 30
  criteria: 'every robot target of the walk test (falls == 0, velocity_rms <= 0.05, heading_error_max
    <= 0.05, step_duration_error_max <= 0.02, spacing_error_max <= 0.05, lateral_error_rms <= 0.03, saturation_fraction
    < 0.05; lateral_error_rms judged as lateral_error_rms_lip, the LIP with the start velocity turned
    into the step frame); rows with jumps: v rms and lateral rms also over the 4 touchdowns after each
    jump'
  rows:
  - condition: v+0.00
    kind: speed
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0052
      heading_error_max: 0.0091
      step_duration_error_max: 0.0
      spacing_error_max: 0.0076
      spacing_min: 0.3975
      lateral_error_rms: 0.002
      lateral_error_rms_lip: 0.002
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.0
      dv: 0.0
      dvl: 0.0
    measured:
      dx:
      - -0.013
      - 0.0275
      u_f:
      - -0.0157
      - 0.0842
      dy:
      - 0.0006
      - 0.0059
      v:
      - -0.0484
      - 0.1844
      vl:
      - 0.0004
      - 0.0201
  - condition: v+0.50
    kind: speed
    command:
      v: 0.5
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.001
      heading_error_max: 0.0119
      step_duration_error_max: 0.0
      spacing_error_max: 0.0027
      spacing_min: 0.3973
      lateral_error_rms: 0.0012
      lateral_error_rms_lip: 0.0012
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1764
      u_f:
      - -0.002
      - 0.0882
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.5
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1013
      - 0.1915
      u_f:
      - 0.0038
      - 0.0921
      dy:
      - 0.0006
      - 0.0046
      v:
      - 0.1834
      - 0.5015
      vl:
      - 0.0003
      - 0.0192
  - condition: v+1.00
    kind: speed
    command:
      v: 1.0
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.003
      heading_error_max: 0.0271
      step_duration_error_max: 0.0
      spacing_error_max: 0.0083
      spacing_min: 0.3835
      lateral_error_rms: 0.0021
      lateral_error_rms_lip: 0.0021
      lateral_step_mean: -0.0
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.3527
      u_f:
      - -0.002
      - 0.1764
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.0
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.3854
      u_f:
      - 0.0038
      - 0.1893
      dy:
      - 0.0005
      - 0.0047
      v:
      - 0.1834
      - 1.0095
      vl:
      - 0.0008
      - 0.0171
  - condition: v+1.10
    kind: speed
    command:
      v: 1.1
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0048
      heading_error_max: 0.0296
      step_duration_error_max: 0.0
      spacing_error_max: 0.0078
      spacing_min: 0.3787
      lateral_error_rms: 0.0026
      lateral_error_rms_lip: 0.0026
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.388
      u_f:
      - -0.002
      - 0.194
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.1
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.4247
      u_f:
      - 0.0038
      - 0.2104
      dy:
      - 0.0008
      - 0.0059
      v:
      - 0.1834
      - 1.1166
      vl:
      - 0.0006
      - 0.0329
  - condition: v+1.20
    kind: speed
    command:
      v: 1.2
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0092
      heading_error_max: 0.0346
      step_duration_error_max: 0.0
      spacing_error_max: 0.012
      spacing_min: 0.3718
      lateral_error_rms: 0.0025
      lateral_error_rms_lip: 0.0025
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.4233
      u_f:
      - -0.002
      - 0.2116
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.4658
      u_f:
      - 0.0038
      - 0.2342
      dy:
      - 0.0004
      - 0.0079
      v:
      - 0.1834
      - 1.2283
      vl:
      - 0.0008
      - 0.0831
  - condition: v+1.30
    kind: speed
    command:
      v: 1.3
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 1
      velocity_rms: 0.321
      heading_error_max: 0.1126
      step_duration_error_max: 0.0
      spacing_error_max: 0.0504
      spacing_min: 0.3686
      lateral_error_rms: 0.0014
      lateral_error_rms_lip: 0.0014
      lateral_step_mean: 0.0013
      saturation_fraction: 0.0447
    pass: false
    failed:
    - falls
    - velocity_rms
    - heading_error_max
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.4585
      u_f:
      - -0.002
      - 0.2293
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.3
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.6213
      u_f:
      - 0.0038
      - 0.2328
      dy:
      - 0.001
      - 0.007
      v:
      - 0.1834
      - 1.7242
      vl:
      - 0.0008
      - 0.1786
  - condition: v-0.10
    kind: speed
    command:
      v: -0.1
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0077
      heading_error_max: 0.0137
      step_duration_error_max: 0.0
      spacing_error_max: 0.009
      spacing_min: 0.3963
      lateral_error_rms: 0.002
      lateral_error_rms_lip: 0.002
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.0353
      - -0.0353
      u_f:
      - -0.0176
      - -0.0176
      dy:
      - 0.0
      - 0.0
      v:
      - -0.1
      - -0.1
      vl:
      - 0.0
      - 0.0
      dv: 0.0
      dvl: 0.0
    measured:
      dx:
      - -0.046
      - 0.0086
      u_f:
      - -0.0379
      - 0.1042
      dy:
      - 0.0007
      - 0.0079
      v:
      - -0.1454
      - 0.1847
      vl:
      - 0.0
      - 0.0306
  - condition: v-0.20
    kind: speed
    command:
      v: -0.2
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.011
      heading_error_max: 0.0187
      step_duration_error_max: 0.0
      spacing_error_max: 0.0111
      spacing_min: 0.3929
      lateral_error_rms: 0.0022
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0002
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.0705
      - -0.0705
      u_f:
      - -0.0353
      - -0.0353
      dy:
      - 0.0
      - 0.0
      v:
      - -0.2
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.0
      dvl: 0.0
    measured:
      dx:
      - -0.0793
      - -0.0104
      u_f:
      - -0.0603
      - 0.1243
      dy:
      - 0.0001
      - 0.0104
      v:
      - -0.2429
      - 0.185
      vl:
      - 0.0003
      - 0.0416
  - condition: v-0.30
    kind: speed
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0042
      heading_error_max: 0.0237
      step_duration_error_max: 0.0
      spacing_error_max: 0.0132
      spacing_min: 0.3894
      lateral_error_rms: 0.002
      lateral_error_rms_lip: 0.002
      lateral_step_mean: 0.0006
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.1
      dvl: 0.0
    measured:
      dx:
      - -0.1126
      - -0.0294
      u_f:
      - -0.0826
      - 0.1443
      dy:
      - 0.0002
      - 0.0129
      v:
      - -0.3406
      - 0.1854
      vl:
      - 0.0012
      - 0.0517
  - condition: v-0.40
    kind: speed
    command:
      v: -0.4
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.005
      heading_error_max: 0.0287
      step_duration_error_max: 0.0
      spacing_error_max: 0.0133
      spacing_min: 0.3867
      lateral_error_rms: 0.0022
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0007
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1411
      - -0.1058
      u_f:
      - -0.0705
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.4
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.1497
      - -0.0486
      u_f:
      - -0.1052
      - 0.1644
      dy:
      - 0.0
      - 0.0163
      v:
      - -0.439
      - 0.1861
      vl:
      - 0.0019
      - 0.0625
  - condition: v-0.50
    kind: speed
    command:
      v: -0.5
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0028
      heading_error_max: 0.0339
      step_duration_error_max: 0.0
      spacing_error_max: 0.0148
      spacing_min: 0.3852
      lateral_error_rms: 0.0015
      lateral_error_rms_lip: 0.0015
      lateral_step_mean: 0.0004
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1764
      - -0.1058
      u_f:
      - -0.0882
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.5
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.1852
      - -0.0475
      u_f:
      - -0.1005
      - 0.1644
      dy:
      - 0.0
      - 0.0195
      v:
      - -0.5071
      - 0.1861
      vl:
      - 0.0012
      - 0.0694
  - condition: v-0.60
    kind: speed
    command:
      v: -0.6
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0031
      heading_error_max: 0.0391
      step_duration_error_max: 0.0
      spacing_error_max: 0.0199
      spacing_min: 0.3801
      lateral_error_rms: 0.0017
      lateral_error_rms_lip: 0.0017
      lateral_step_mean: 0.0004
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.2116
      - -0.1058
      u_f:
      - -0.1058
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.6
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.2212
      - -0.0465
      u_f:
      - -0.123
      - 0.1644
      dy:
      - 0.0002
      - 0.0219
      v:
      - -0.6115
      - 0.1861
      vl:
      - 0.0
      - 0.0727
  - condition: v-0.80
    kind: speed
    command:
      v: -0.8
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0009
      heading_error_max: 0.048
      step_duration_error_max: 0.0
      spacing_error_max: 0.0185
      spacing_min: 0.3815
      lateral_error_rms: 0.0017
      lateral_error_rms_lip: 0.0017
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.2822
      - -0.1058
      u_f:
      - -0.1411
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.8
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.2945
      - -0.0465
      u_f:
      - -0.1405
      - 0.1644
      dy:
      - 0.0002
      - 0.019
      v:
      - -0.8004
      - 0.1861
      vl:
      - 0.0019
      - 0.0627
  - condition: v-1.00
    kind: speed
    command:
      v: -1.0
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0022
      heading_error_max: 0.06
      step_duration_error_max: 0.0
      spacing_error_max: 0.0074
      spacing_min: 0.3824
      lateral_error_rms: 0.0023
      lateral_error_rms_lip: 0.0023
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    lip:
      dx:
      - -0.3527
      - -0.1058
      u_f:
      - -0.1764
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -1.0
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.3686
      - -0.0465
      u_f:
      - -0.174
      - 0.1644
      dy:
      - 0.0004
      - 0.0189
      v:
      - -1.0005
      - 0.1861
      vl:
      - 0.0019
      - 0.0588
  - condition: v+0.40_turn+0.10
    kind: turn
    command:
      v: 0.4
      dtheta: 0.1
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0062
      heading_error_max: 0.0156
      step_duration_error_max: 0.0
      spacing_error_max: 0.0105
      spacing_min: 0.3895
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: -0.0066
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1609
      u_f:
      - 0.0038
      - 0.0873
      dy:
      - 0.0018
      - 0.0092
      v:
      - 0.1834
      - 0.4072
      vl:
      - 0.0003
      - 0.0195
  - condition: v+0.40_turn-0.10
    kind: turn
    command:
      v: 0.4
      dtheta: -0.1
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0061
      heading_error_max: 0.0149
      step_duration_error_max: 0.0
      spacing_error_max: 0.0154
      spacing_min: 0.3893
      lateral_error_rms: 0.0071
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0067
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1607
      u_f:
      - 0.0038
      - 0.0833
      dy:
      - 0.0
      - 0.0092
      v:
      - 0.1834
      - 0.407
      vl:
      - 0.0002
      - 0.0195
  - condition: v+0.40_turn+0.15
    kind: turn
    command:
      v: 0.4
      dtheta: 0.15
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0093
      heading_error_max: 0.0194
      step_duration_error_max: 0.0
      spacing_error_max: 0.0135
      spacing_min: 0.3865
      lateral_error_rms: 0.0103
      lateral_error_rms_lip: 0.0028
      lateral_step_mean: -0.0099
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1655
      u_f:
      - 0.0038
      - 0.0938
      dy:
      - 0.0018
      - 0.0132
      v:
      - 0.1834
      - 0.4098
      vl:
      - 0.0
      - 0.0195
  - condition: v+0.40_turn-0.15
    kind: turn
    command:
      v: 0.4
      dtheta: -0.15
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.009
      heading_error_max: 0.0186
      step_duration_error_max: 0.0
      spacing_error_max: 0.0233
      spacing_min: 0.3848
      lateral_error_rms: 0.0105
      lateral_error_rms_lip: 0.0029
      lateral_step_mean: 0.0101
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1644
      u_f:
      - 0.0038
      - 0.0878
      dy:
      - 0.0004
      - 0.0132
      v:
      - 0.1834
      - 0.4105
      vl:
      - 0.0
      - 0.0239
  - condition: v+0.40_turn+0.20
    kind: turn
    command:
      v: 0.4
      dtheta: 0.2
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0125
      heading_error_max: 0.0231
      step_duration_error_max: 0.0
      spacing_error_max: 0.0172
      spacing_min: 0.3828
      lateral_error_rms: 0.0137
      lateral_error_rms_lip: 0.0035
      lateral_step_mean: -0.0133
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.17
      u_f:
      - 0.0038
      - 0.1
      dy:
      - 0.0019
      - 0.0174
      v:
      - 0.1834
      - 0.413
      vl:
      - 0.0001
      - 0.0242
  - condition: v+0.40_turn-0.20
    kind: turn
    command:
      v: 0.4
      dtheta: -0.2
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0121
      heading_error_max: 0.0224
      step_duration_error_max: 0.0
      spacing_error_max: 0.0315
      spacing_min: 0.3817
      lateral_error_rms: 0.014
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: 0.0135
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1684
      u_f:
      - 0.0038
      - 0.0924
      dy:
      - 0.0005
      - 0.0174
      v:
      - 0.1834
      - 0.4138
      vl:
      - 0.0003
      - 0.0321
  - condition: v+0.40_turn+0.26
    kind: turn
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0166
      heading_error_max: 0.0277
      step_duration_error_max: 0.0
      spacing_error_max: 0.0244
      spacing_min: 0.3778
      lateral_error_rms: 0.0178
      lateral_error_rms_lip: 0.0045
      lateral_step_mean: -0.0173
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1756
      u_f:
      - 0.0038
      - 0.107
      dy:
      - 0.002
      - 0.0226
      v:
      - 0.1834
      - 0.4177
      vl:
      - 0.0002
      - 0.0328
  - condition: v+0.40_turn-0.26
    kind: turn
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.016
      heading_error_max: 0.0268
      step_duration_error_max: 0.0
      spacing_error_max: 0.0378
      spacing_min: 0.3778
      lateral_error_rms: 0.0182
      lateral_error_rms_lip: 0.0048
      lateral_step_mean: 0.0175
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1733
      u_f:
      - 0.0038
      - 0.0984
      dy:
      - 0.0008
      - 0.0226
      v:
      - 0.1834
      - 0.4183
      vl:
      - 0.0004
      - 0.0401
  - condition: v+0.40_turn+0.30
    kind: turn
    command:
      v: 0.4
      dtheta: 0.3
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0195
      heading_error_max: 0.0306
      step_duration_error_max: 0.0
      spacing_error_max: 0.0309
      spacing_min: 0.3743
      lateral_error_rms: 0.0206
      lateral_error_rms_lip: 0.0053
      lateral_step_mean: -0.0199
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1794
      u_f:
      - 0.0038
      - 0.1114
      dy:
      - 0.0021
      - 0.0262
      v:
      - 0.1834
      - 0.4216
      vl:
      - 0.0004
      - 0.0391
  - condition: v+0.40_turn-0.30
    kind: turn
    command:
      v: 0.4
      dtheta: -0.3
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0187
      heading_error_max: 0.0297
      step_duration_error_max: 0.0
      spacing_error_max: 0.042
      spacing_min: 0.3743
      lateral_error_rms: 0.021
      lateral_error_rms_lip: 0.0056
      lateral_step_mean: 0.0202
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1765
      u_f:
      - 0.0038
      - 0.1024
      dy:
      - 0.0006
      - 0.0262
      v:
      - 0.1834
      - 0.4217
      vl:
      - 0.0005
      - 0.0462
  - condition: v+0.40_turn+0.35
    kind: turn
    command:
      v: 0.4
      dtheta: 0.35
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.023
      heading_error_max: 0.0342
      step_duration_error_max: 0.0
      spacing_error_max: 0.0393
      spacing_min: 0.369
      lateral_error_rms: 0.0241
      lateral_error_rms_lip: 0.0064
      lateral_step_mean: -0.0233
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.184
      u_f:
      - 0.0038
      - 0.1165
      dy:
      - 0.0022
      - 0.0309
      v:
      - 0.1834
      - 0.4265
      vl:
      - 0.0007
      - 0.0468
  - condition: v+0.40_turn-0.35
    kind: turn
    command:
      v: 0.4
      dtheta: -0.35
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.022
      heading_error_max: 0.0334
      step_duration_error_max: 0.0
      spacing_error_max: 0.0477
      spacing_min: 0.3697
      lateral_error_rms: 0.0246
      lateral_error_rms_lip: 0.0067
      lateral_step_mean: 0.0236
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1806
      u_f:
      - 0.0038
      - 0.1074
      dy:
      - 0.0002
      - 0.0309
      v:
      - 0.1834
      - 0.4256
      vl:
      - 0.0001
      - 0.0535
  - condition: v+0.40_turn+0.40
    kind: turn
    command:
      v: 0.4
      dtheta: 0.4
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0268
      heading_error_max: 0.0378
      step_duration_error_max: 0.0
      spacing_error_max: 0.0455
      spacing_min: 0.3602
      lateral_error_rms: 0.0276
      lateral_error_rms_lip: 0.0076
      lateral_step_mean: -0.0265
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1887
      u_f:
      - -0.0016
      - 0.1212
      dy:
      - 0.0023
      - 0.0356
      v:
      - 0.1834
      - 0.4328
      vl:
      - 0.0008
      - 0.053
  - condition: v+0.40_turn-0.40
    kind: turn
    command:
      v: 0.4
      dtheta: -0.4
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0256
      heading_error_max: 0.0371
      step_duration_error_max: 0.0
      spacing_error_max: 0.0532
      spacing_min: 0.3679
      lateral_error_rms: 0.0281
      lateral_error_rms_lip: 0.0081
      lateral_step_mean: 0.027
      saturation_fraction: 0.0
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1846
      u_f:
      - 0.0038
      - 0.1125
      dy:
      - 0.0005
      - 0.0356
      v:
      - 0.1834
      - 0.4302
      vl:
      - 0.0
      - 0.0615
  - condition: v+0.00_turn+0.35
    kind: turn
    command:
      v: 0.0
      dtheta: 0.35
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0279
      heading_error_max: 0.034
      step_duration_error_max: 0.0
      spacing_error_max: 0.0107
      spacing_min: 0.3956
      lateral_error_rms: 0.0041
      lateral_error_rms_lip: 0.0041
      lateral_step_mean: 0.0008
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.0
      dv: 0.0
      dvl: 0.0
    measured:
      dx:
      - -0.0225
      - 0.0336
      u_f:
      - -0.0337
      - 0.0842
      dy:
      - 0.0008
      - 0.0076
      v:
      - -0.0484
      - 0.1844
      vl:
      - 0.0004
      - 0.0201
  - condition: v+0.00_turn-0.35
    kind: turn
    command:
      v: 0.0
      dtheta: -0.35
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0288
      heading_error_max: 0.0354
      step_duration_error_max: 0.0
      spacing_error_max: 0.0214
      spacing_min: 0.382
      lateral_error_rms: 0.0043
      lateral_error_rms_lip: 0.0043
      lateral_step_mean: -0.0005
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.0
      dv: 0.0
      dvl: 0.0
    measured:
      dx:
      - -0.0281
      - 0.0354
      u_f:
      - -0.0452
      - 0.0842
      dy:
      - 0.0003
      - 0.0071
      v:
      - -0.0484
      - 0.1844
      vl:
      - 0.0004
      - 0.0201
  - condition: v+1.20_turn+0.26
    kind: turn
    command:
      v: 1.2
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 1
      velocity_rms: null
      heading_error_max: 0.9055
      step_duration_error_max: 0.0
      spacing_error_max: null
      spacing_min: 0.2748
      lateral_error_rms: null
      lateral_error_rms_lip: null
      lateral_step_mean: null
      saturation_fraction: 0.076
    pass: false
    failed:
    - falls
    - velocity_rms
    - heading_error_max
    - spacing_error_max
    - lateral_error_rms
    - saturation_fraction
    lip:
      dx:
      - 0.1058
      - 0.4233
      u_f:
      - -0.002
      - 0.2116
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.5865
      u_f:
      - -0.1057
      - 0.1389
      dy:
      - 0.0003
      - 0.0879
      v:
      - -1.6541
      - 1.3404
      vl:
      - 0.0008
      - 1.1614
  - condition: v+1.10_turn+0.26
    kind: turn
    command:
      v: 1.1
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 1
      velocity_rms: 0.1992
      heading_error_max: 0.0921
      step_duration_error_max: 0.0
      spacing_error_max: 0.1911
      spacing_min: 0.3127
      lateral_error_rms: 0.0723
      lateral_error_rms_lip: 0.0283
      lateral_step_mean: -0.0694
      saturation_fraction: 0.0525
    pass: false
    failed:
    - falls
    - velocity_rms
    - heading_error_max
    - spacing_error_max
    - saturation_fraction
    lip:
      dx:
      - 0.1058
      - 0.388
      u_f:
      - -0.002
      - 0.194
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.1
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.5229
      u_f:
      - 0.0038
      - 0.2345
      dy:
      - 0.0002
      - 0.1178
      v:
      - 0.1834
      - 1.5244
      vl:
      - 0.0008
      - 0.4857
  - condition: v+1.00_turn+0.26
    kind: turn
    command:
      v: 1.0
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0337
      heading_error_max: 0.0592
      step_duration_error_max: 0.0
      spacing_error_max: 0.0798
      spacing_min: 0.3362
      lateral_error_rms: 0.0591
      lateral_error_rms_lip: 0.0155
      lateral_step_mean: -0.0585
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.3527
      u_f:
      - -0.002
      - 0.1764
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.0
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.4131
      u_f:
      - 0.0038
      - 0.2093
      dy:
      - 0.0
      - 0.0647
      v:
      - 0.1834
      - 1.0928
      vl:
      - 0.0008
      - 0.1725
  - condition: v+0.90_turn+0.26
    kind: turn
    command:
      v: 0.9
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0239
      heading_error_max: 0.0431
      step_duration_error_max: 0.0
      spacing_error_max: 0.0575
      spacing_min: 0.3516
      lateral_error_rms: 0.0467
      lateral_error_rms_lip: 0.0076
      lateral_step_mean: -0.0464
      saturation_fraction: 0.0
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.3175
      u_f:
      - -0.002
      - 0.1587
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.9
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.3633
      u_f:
      - 0.0038
      - 0.1845
      dy:
      - 0.0009
      - 0.0499
      v:
      - 0.1834
      - 0.9377
      vl:
      - 0.0008
      - 0.1193
  - condition: v+0.80_turn+0.26
    kind: turn
    command:
      v: 0.8
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0205
      heading_error_max: 0.0399
      step_duration_error_max: 0.0
      spacing_error_max: 0.0456
      spacing_min: 0.3581
      lateral_error_rms: 0.0379
      lateral_error_rms_lip: 0.0059
      lateral_step_mean: -0.0375
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2822
      u_f:
      - -0.002
      - 0.1411
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.8
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.3242
      u_f:
      - 0.0038
      - 0.1649
      dy:
      - 0.0009
      - 0.0416
      v:
      - 0.1834
      - 0.8275
      vl:
      - 0.0008
      - 0.0842
  - condition: v+0.80_turn-0.26
    kind: turn
    command:
      v: 0.8
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0202
      heading_error_max: 0.0407
      step_duration_error_max: 0.0
      spacing_error_max: 0.053
      spacing_min: 0.3576
      lateral_error_rms: 0.0382
      lateral_error_rms_lip: 0.0048
      lateral_step_mean: 0.038
      saturation_fraction: 0.0
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.2822
      u_f:
      - -0.002
      - 0.1411
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.8
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.323
      u_f:
      - 0.0038
      - 0.1651
      dy:
      - 0.0009
      - 0.0416
      v:
      - 0.1834
      - 0.8252
      vl:
      - 0.0008
      - 0.0753
  - condition: v+0.70_turn+0.26
    kind: turn
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0182
      heading_error_max: 0.0369
      step_duration_error_max: 0.0
      spacing_error_max: 0.0379
      spacing_min: 0.3631
      lateral_error_rms: 0.0323
      lateral_error_rms_lip: 0.0049
      lateral_step_mean: -0.0319
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.2863
      u_f:
      - 0.0038
      - 0.1479
      dy:
      - 0.0014
      - 0.0362
      v:
      - 0.1834
      - 0.7227
      vl:
      - 0.0008
      - 0.0658
  - condition: v+0.70_turn-0.26
    kind: turn
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0175
      heading_error_max: 0.0378
      step_duration_error_max: 0.0
      spacing_error_max: 0.0475
      spacing_min: 0.3635
      lateral_error_rms: 0.0326
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: 0.0324
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.285
      u_f:
      - 0.0038
      - 0.1475
      dy:
      - 0.0014
      - 0.0362
      v:
      - 0.1834
      - 0.7204
      vl:
      - 0.0004
      - 0.0646
  - condition: v+0.70_turn+0.30
    kind: turn
    command:
      v: 0.7
      dtheta: 0.3
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.022
      heading_error_max: 0.0398
      step_duration_error_max: 0.0
      spacing_error_max: 0.0472
      spacing_min: 0.3596
      lateral_error_rms: 0.0375
      lateral_error_rms_lip: 0.0061
      lateral_step_mean: -0.037
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.2893
      u_f:
      - 0.0038
      - 0.1492
      dy:
      - 0.0014
      - 0.0423
      v:
      - 0.1834
      - 0.7296
      vl:
      - 0.0008
      - 0.0801
  - condition: v+0.70_turn-0.30
    kind: turn
    command:
      v: 0.7
      dtheta: -0.3
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0211
      heading_error_max: 0.0407
      step_duration_error_max: 0.0
      spacing_error_max: 0.0537
      spacing_min: 0.3595
      lateral_error_rms: 0.0379
      lateral_error_rms_lip: 0.0046
      lateral_step_mean: 0.0376
      saturation_fraction: 0.0
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.2878
      u_f:
      - 0.0038
      - 0.1508
      dy:
      - 0.0014
      - 0.0423
      v:
      - 0.1834
      - 0.7248
      vl:
      - 0.0004
      - 0.0741
  - condition: v+0.40_side+0.05
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.05
    metrics:
      falls: 0
      velocity_rms: 0.0013
      heading_error_max: 0.0101
      step_duration_error_max: 0.0
      spacing_error_max: 0.0147
      spacing_min: 0.345
      lateral_error_rms: 0.0032
      lateral_error_rms_lip: 0.0032
      lateral_step_mean: 0.0522
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.05
      - 0.05
      v:
      - 0.2
      - 0.4
      vl:
      - 0.1418
      - 0.1418
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1537
      u_f:
      - 0.0035
      - 0.0747
      dy:
      - 0.0311
      - 0.0549
      v:
      - 0.1829
      - 0.4017
      vl:
      - 0.0
      - 0.1476
  - condition: v+0.40_side-0.05
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.05
    metrics:
      falls: 0
      velocity_rms: 0.0013
      heading_error_max: 0.0101
      step_duration_error_max: 0.0
      spacing_error_max: 0.0055
      spacing_min: 0.345
      lateral_error_rms: 0.0033
      lateral_error_rms_lip: 0.0033
      lateral_step_mean: -0.052
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.05
      - 0.05
      v:
      - 0.2
      - 0.4
      vl:
      - 0.1418
      - 0.1418
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1021
      - 0.1538
      u_f:
      - 0.0041
      - 0.0743
      dy:
      - 0.0221
      - 0.0549
      v:
      - 0.1837
      - 0.4013
      vl:
      - 0.001
      - 0.1428
  - condition: v+0.40_side+0.10
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0015
      heading_error_max: 0.0119
      step_duration_error_max: 0.0
      spacing_error_max: 0.0253
      spacing_min: 0.2912
      lateral_error_rms: 0.0061
      lateral_error_rms_lip: 0.0061
      lateral_step_mean: 0.1045
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.102
      - 0.1543
      u_f:
      - 0.003
      - 0.0754
      dy:
      - 0.0575
      - 0.1083
      v:
      - 0.1823
      - 0.4023
      vl:
      - 0.0012
      - 0.2861
  - condition: v+0.40_side-0.10
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0017
      heading_error_max: 0.0116
      step_duration_error_max: 0.0
      spacing_error_max: 0.0143
      spacing_min: 0.2912
      lateral_error_rms: 0.0062
      lateral_error_rms_lip: 0.0062
      lateral_step_mean: -0.1042
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.1021
      - 0.1543
      u_f:
      - 0.0043
      - 0.0754
      dy:
      - 0.0489
      - 0.1083
      v:
      - 0.1837
      - 0.4024
      vl:
      - 0.0009
      - 0.2862
  - condition: v+0.40_side+0.15
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0038
      heading_error_max: 0.0135
      step_duration_error_max: 0.0
      spacing_error_max: 0.028
      spacing_min: 0.2372
      lateral_error_rms: 0.0092
      lateral_error_rms_lip: 0.0092
      lateral_step_mean: 0.1575
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1019
      - 0.1553
      u_f:
      - 0.0026
      - 0.0771
      dy:
      - 0.0788
      - 0.1616
      v:
      - 0.1817
      - 0.4049
      vl:
      - 0.0026
      - 0.4292
  - condition: v+0.40_side-0.15
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0039
      heading_error_max: 0.0132
      step_duration_error_max: 0.0
      spacing_error_max: 0.0127
      spacing_min: 0.2373
      lateral_error_rms: 0.0091
      lateral_error_rms_lip: 0.0091
      lateral_step_mean: -0.1573
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.102
      - 0.1551
      u_f:
      - 0.0045
      - 0.0771
      dy:
      - 0.0708
      - 0.1616
      v:
      - 0.1837
      - 0.4052
      vl:
      - 0.0006
      - 0.4292
  - condition: v+0.40_side+0.20
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0095
      heading_error_max: 0.0146
      step_duration_error_max: 0.0
      spacing_error_max: 0.022
      spacing_min: 0.1834
      lateral_error_rms: 0.0121
      lateral_error_rms_lip: 0.0121
      lateral_step_mean: 0.2096
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1021
      - 0.1567
      u_f:
      - 0.0026
      - 0.08
      dy:
      - 0.0775
      - 0.215
      v:
      - 0.1817
      - 0.4114
      vl:
      - 0.0026
      - 0.5726
  - condition: v+0.40_side-0.20
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0097
      heading_error_max: 0.0145
      step_duration_error_max: 0.0
      spacing_error_max: 0.0166
      spacing_min: 0.1834
      lateral_error_rms: 0.0119
      lateral_error_rms_lip: 0.0119
      lateral_step_mean: -0.2095
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.102
      - 0.1566
      u_f:
      - 0.0045
      - 0.08
      dy:
      - 0.0696
      - 0.2149
      v:
      - 0.1837
      - 0.4118
      vl:
      - 0.0006
      - 0.5726
  - condition: v+0.40_side+0.25
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.25
    metrics:
      falls: 0
      velocity_rms: 0.0192
      heading_error_max: 0.0157
      step_duration_error_max: 0.0
      spacing_error_max: 0.0215
      spacing_min: 0.1285
      lateral_error_rms: 0.0152
      lateral_error_rms_lip: 0.0152
      lateral_step_mean: 0.263
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.7088
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1021
      - 0.1607
      u_f:
      - 0.0026
      - 0.0845
      dy:
      - 0.0772
      - 0.2688
      v:
      - 0.1817
      - 0.4251
      vl:
      - 0.0026
      - 0.7159
  - condition: v+0.40_side-0.25
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.25
    metrics:
      falls: 0
      velocity_rms: 0.0193
      heading_error_max: 0.0157
      step_duration_error_max: 0.0
      spacing_error_max: 0.0215
      spacing_min: 0.1285
      lateral_error_rms: 0.0151
      lateral_error_rms_lip: 0.0151
      lateral_step_mean: -0.2629
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.7088
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.102
      - 0.1609
      u_f:
      - 0.0045
      - 0.0842
      dy:
      - 0.0693
      - 0.2688
      v:
      - 0.1837
      - 0.4256
      vl:
      - 0.0006
      - 0.716
  - condition: v+0.40_side+0.30
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.3
    metrics:
      falls: 1
      velocity_rms: 0.2769
      heading_error_max: 0.4668
      step_duration_error_max: 0.0
      spacing_error_max: 0.1205
      spacing_min: 0.1123
      lateral_error_rms: 0.1017
      lateral_error_rms_lip: 0.1017
      lateral_step_mean: 0.3625
      saturation_fraction: 0.0673
    pass: false
    failed:
    - falls
    - velocity_rms
    - heading_error_max
    - spacing_error_max
    - lateral_error_rms
    - saturation_fraction
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.3
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.8505
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1021
      - 0.1627
      u_f:
      - -0.0039
      - 0.0856
      dy:
      - 0.0772
      - 0.516
      v:
      - -0.1551
      - 0.4269
      vl:
      - 0.0026
      - 1.5272
  - condition: v+0.00_side+0.25
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.25
    metrics:
      falls: 0
      velocity_rms: 0.0221
      heading_error_max: 0.0214
      step_duration_error_max: 0.0
      spacing_error_max: 0.0223
      spacing_min: 0.1277
      lateral_error_rms: 0.0159
      lateral_error_rms_lip: 0.0159
      lateral_step_mean: 0.2639
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.7088
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0101
      - 0.0277
      u_f:
      - -0.0142
      - 0.0832
      dy:
      - 0.0789
      - 0.2704
      v:
      - -0.047
      - 0.1836
      vl:
      - 0.0032
      - 0.7187
  - condition: v+0.00_side-0.25
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.25
    metrics:
      falls: 0
      velocity_rms: 0.0226
      heading_error_max: 0.0214
      step_duration_error_max: 0.0
      spacing_error_max: 0.0222
      spacing_min: 0.1278
      lateral_error_rms: 0.0158
      lateral_error_rms_lip: 0.0158
      lateral_step_mean: -0.2635
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.7088
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0144
      - 0.0269
      u_f:
      - -0.0181
      - 0.0848
      dy:
      - 0.0688
      - 0.2703
      v:
      - -0.0528
      - 0.1851
      vl:
      - 0.0006
      - 0.7185
  - condition: v+0.70_side+0.25
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.25
    metrics:
      falls: 0
      velocity_rms: 0.0153
      heading_error_max: 0.0233
      step_duration_error_max: 0.0
      spacing_error_max: 0.021
      spacing_min: 0.129
      lateral_error_rms: 0.0144
      lateral_error_rms_lip: 0.0144
      lateral_step_mean: 0.2618
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.7088
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1006
      - 0.2751
      u_f:
      - 0.0026
      - 0.1398
      dy:
      - 0.0771
      - 0.2688
      v:
      - 0.1817
      - 0.7222
      vl:
      - 0.0026
      - 0.7193
  - condition: v+0.70_side-0.25
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: -0.25
    metrics:
      falls: 0
      velocity_rms: 0.0159
      heading_error_max: 0.0236
      step_duration_error_max: 0.0
      spacing_error_max: 0.021
      spacing_min: 0.129
      lateral_error_rms: 0.0144
      lateral_error_rms_lip: 0.0144
      lateral_step_mean: -0.2617
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.7088
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1003
      - 0.277
      u_f:
      - 0.0045
      - 0.1415
      dy:
      - 0.0695
      - 0.2688
      v:
      - 0.1837
      - 0.7285
      vl:
      - 0.0006
      - 0.7193
  - condition: v+0.40_turn+0.26_side+0.25
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.25
    metrics:
      falls: 0
      velocity_rms: 0.0312
      heading_error_max: 0.0382
      step_duration_error_max: 0.0
      spacing_error_max: 0.0204
      spacing_min: 0.1426
      lateral_error_rms: 0.0111
      lateral_error_rms_lip: 0.0149
      lateral_step_mean: 0.241
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.7088
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1021
      - 0.2133
      u_f:
      - 0.0026
      - 0.1659
      dy:
      - 0.0772
      - 0.248
      v:
      - 0.1817
      - 0.4337
      vl:
      - 0.0026
      - 0.714
  - condition: v+0.40_turn+0.26_side-0.25
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.25
    metrics:
      falls: 1
      velocity_rms: 0.8588
      heading_error_max: 0.094
      step_duration_error_max: 0.0
      spacing_error_max: 0.0772
      spacing_min: 0.1386
      lateral_error_rms: 0.1663
      lateral_error_rms_lip: 0.1546
      lateral_step_mean: -0.3916
      saturation_fraction: 0.0565
    pass: false
    failed:
    - falls
    - velocity_rms
    - heading_error_max
    - spacing_error_max
    - lateral_error_rms
    - saturation_fraction
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.25
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.7088
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.0854
      - 0.1745
      u_f:
      - -0.0775
      - 0.0732
      dy:
      - 0.0693
      - 0.5082
      v:
      - -1.0867
      - 0.478
      vl:
      - 0.0006
      - 1.1559
  - condition: v+0.70_side+0.20
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0121
      heading_error_max: 0.0227
      step_duration_error_max: 0.0
      spacing_error_max: 0.0169
      spacing_min: 0.1831
      lateral_error_rms: 0.0119
      lateral_error_rms_lip: 0.0119
      lateral_step_mean: 0.21
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1006
      - 0.2719
      u_f:
      - 0.0026
      - 0.137
      dy:
      - 0.0774
      - 0.2151
      v:
      - 0.1817
      - 0.7147
      vl:
      - 0.0026
      - 0.5779
  - condition: v+0.70_side-0.20
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0125
      heading_error_max: 0.0232
      step_duration_error_max: 0.0
      spacing_error_max: 0.0167
      spacing_min: 0.1833
      lateral_error_rms: 0.0118
      lateral_error_rms_lip: 0.0118
      lateral_step_mean: -0.2099
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1003
      - 0.2728
      u_f:
      - 0.0045
      - 0.1376
      dy:
      - 0.0698
      - 0.2151
      v:
      - 0.1837
      - 0.7181
      vl:
      - 0.0006
      - 0.578
  - condition: v+0.40_turn+0.26_side+0.20
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0242
      heading_error_max: 0.0364
      step_duration_error_max: 0.0
      spacing_error_max: 0.0203
      spacing_min: 0.1981
      lateral_error_rms: 0.0121
      lateral_error_rms_lip: 0.012
      lateral_step_mean: 0.1892
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1021
      - 0.2028
      u_f:
      - 0.0026
      - 0.1531
      dy:
      - 0.0775
      - 0.1951
      v:
      - 0.1817
      - 0.425
      vl:
      - 0.0026
      - 0.5676
  - condition: v+0.40_turn+0.26_side-0.20
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0143
      heading_error_max: 0.0172
      step_duration_error_max: 0.0
      spacing_error_max: 0.0471
      spacing_min: 0.1529
      lateral_error_rms: 0.0272
      lateral_error_rms_lip: 0.0144
      lateral_step_mean: -0.2255
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.102
      - 0.171
      u_f:
      - -0.0279
      - 0.0732
      dy:
      - 0.0696
      - 0.2334
      v:
      - 0.1837
      - 0.4622
      vl:
      - 0.0006
      - 0.576
  - condition: v+0.70_turn+0.26_side+0.20
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0153
      heading_error_max: 0.0433
      step_duration_error_max: 0.0
      spacing_error_max: 0.0415
      spacing_min: 0.222
      lateral_error_rms: 0.0348
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: 0.1653
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1006
      - 0.3188
      u_f:
      - 0.0026
      - 0.2036
      dy:
      - 0.0774
      - 0.173
      v:
      - 0.1817
      - 0.7181
      vl:
      - 0.0026
      - 0.6271
  - condition: v+0.70_turn+0.26_side-0.20
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: -0.2
    metrics:
      falls: 1
      velocity_rms: 0.036
      heading_error_max: 0.0289
      step_duration_error_max: 0.0
      spacing_error_max: 0.1102
      spacing_min: 0.1433
      lateral_error_rms: 0.0958
      lateral_error_rms_lip: 0.0788
      lateral_step_mean: -0.2664
      saturation_fraction: 0.0288
    pass: false
    failed:
    - falls
    - spacing_error_max
    - lateral_error_rms
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.2
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.567
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1003
      - 0.2745
      u_f:
      - 0.0001
      - 0.116
      dy:
      - 0.0698
      - 0.4627
      v:
      - 0.1837
      - 0.7474
      vl:
      - 0.0006
      - 1.5385
  - condition: v+0.70_side+0.15
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0028
      heading_error_max: 0.0219
      step_duration_error_max: 0.0
      spacing_error_max: 0.0128
      spacing_min: 0.2372
      lateral_error_rms: 0.0088
      lateral_error_rms_lip: 0.0088
      lateral_step_mean: 0.1576
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1004
      - 0.2694
      u_f:
      - 0.0026
      - 0.1328
      dy:
      - 0.0787
      - 0.1612
      v:
      - 0.1817
      - 0.706
      vl:
      - 0.0026
      - 0.4322
  - condition: v+0.70_side-0.15
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0031
      heading_error_max: 0.0221
      step_duration_error_max: 0.0
      spacing_error_max: 0.0128
      spacing_min: 0.2372
      lateral_error_rms: 0.0087
      lateral_error_rms_lip: 0.0087
      lateral_step_mean: -0.1576
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1003
      - 0.2695
      u_f:
      - 0.0045
      - 0.133
      dy:
      - 0.071
      - 0.1612
      v:
      - 0.1837
      - 0.7066
      vl:
      - 0.0006
      - 0.4322
  - condition: v+0.40_turn+0.26_side+0.15
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0204
      heading_error_max: 0.0343
      step_duration_error_max: 0.0
      spacing_error_max: 0.021
      spacing_min: 0.2535
      lateral_error_rms: 0.0128
      lateral_error_rms_lip: 0.0093
      lateral_step_mean: 0.1378
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1019
      - 0.1941
      u_f:
      - 0.0026
      - 0.142
      dy:
      - 0.0788
      - 0.1423
      v:
      - 0.1817
      - 0.4211
      vl:
      - 0.0026
      - 0.4278
  - condition: v+0.40_turn+0.26_side-0.15
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0158
      heading_error_max: 0.0206
      step_duration_error_max: 0.0
      spacing_error_max: 0.0377
      spacing_min: 0.2126
      lateral_error_rms: 0.0247
      lateral_error_rms_lip: 0.0111
      lateral_step_mean: -0.1733
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.102
      - 0.1727
      u_f:
      - -0.0196
      - 0.0749
      dy:
      - 0.0708
      - 0.1804
      v:
      - 0.1837
      - 0.4525
      vl:
      - 0.0006
      - 0.4293
  - condition: v+0.70_turn+0.26_side+0.15
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0178
      heading_error_max: 0.0421
      step_duration_error_max: 0.0
      spacing_error_max: 0.0333
      spacing_min: 0.2749
      lateral_error_rms: 0.0304
      lateral_error_rms_lip: 0.0048
      lateral_step_mean: 0.1197
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1004
      - 0.3081
      u_f:
      - 0.0026
      - 0.1884
      dy:
      - 0.0787
      - 0.1287
      v:
      - 0.1817
      - 0.7177
      vl:
      - 0.0026
      - 0.4497
  - condition: v+0.70_turn+0.26_side-0.15
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0081
      heading_error_max: 0.0314
      step_duration_error_max: 0.0
      spacing_error_max: 0.0538
      spacing_min: 0.1962
      lateral_error_rms: 0.0386
      lateral_error_rms_lip: 0.012
      lateral_step_mean: -0.1877
      saturation_fraction: 0.0
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.1058
      - 0.15
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.4253
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1003
      - 0.2759
      u_f:
      - 0.0045
      - 0.1163
      dy:
      - 0.071
      - 0.1932
      v:
      - 0.1837
      - 0.7507
      vl:
      - 0.0006
      - 0.4321
  - condition: v+0.70_side+0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.001
      heading_error_max: 0.0209
      step_duration_error_max: 0.0
      spacing_error_max: 0.009
      spacing_min: 0.291
      lateral_error_rms: 0.0059
      lateral_error_rms_lip: 0.0059
      lateral_step_mean: 0.105
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.1005
      - 0.2685
      u_f:
      - 0.003
      - 0.1311
      dy:
      - 0.0574
      - 0.1074
      v:
      - 0.1823
      - 0.7035
      vl:
      - 0.0012
      - 0.2892
  - condition: v+0.70_side-0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.001
      heading_error_max: 0.021
      step_duration_error_max: 0.0
      spacing_error_max: 0.009
      spacing_min: 0.291
      lateral_error_rms: 0.0058
      lateral_error_rms_lip: 0.0058
      lateral_step_mean: -0.1051
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.1005
      - 0.2684
      u_f:
      - 0.0043
      - 0.1308
      dy:
      - 0.049
      - 0.1074
      v:
      - 0.1837
      - 0.7024
      vl:
      - 0.0009
      - 0.2893
  - condition: v+0.40_turn+0.26_side+0.10
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0177
      heading_error_max: 0.0323
      step_duration_error_max: 0.0
      spacing_error_max: 0.0191
      spacing_min: 0.3092
      lateral_error_rms: 0.0145
      lateral_error_rms_lip: 0.0064
      lateral_step_mean: 0.0858
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.102
      - 0.1861
      u_f:
      - 0.003
      - 0.1308
      dy:
      - 0.0575
      - 0.0894
      v:
      - 0.1823
      - 0.4179
      vl:
      - 0.0012
      - 0.2865
  - condition: v+0.40_turn+0.26_side-0.10
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.017
      heading_error_max: 0.0231
      step_duration_error_max: 0.0
      spacing_error_max: 0.0334
      spacing_min: 0.2676
      lateral_error_rms: 0.022
      lateral_error_rms_lip: 0.0087
      lateral_step_mean: -0.1207
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.1021
      - 0.1727
      u_f:
      - -0.0049
      - 0.0852
      dy:
      - 0.0489
      - 0.1281
      v:
      - 0.1837
      - 0.437
      vl:
      - 0.0009
      - 0.2855
  - condition: v+0.70_turn+0.26_side+0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0187
      heading_error_max: 0.0407
      step_duration_error_max: 0.0
      spacing_error_max: 0.034
      spacing_min: 0.3231
      lateral_error_rms: 0.0301
      lateral_error_rms_lip: 0.0045
      lateral_step_mean: 0.07
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.1005
      - 0.2999
      u_f:
      - 0.003
      - 0.1743
      dy:
      - 0.0574
      - 0.0882
      v:
      - 0.1823
      - 0.7196
      vl:
      - 0.0012
      - 0.3107
  - condition: v+0.70_turn+0.26_side-0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0161
      heading_error_max: 0.0332
      step_duration_error_max: 0.0
      spacing_error_max: 0.0475
      spacing_min: 0.254
      lateral_error_rms: 0.0362
      lateral_error_rms_lip: 0.0091
      lateral_step_mean: -0.1355
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0853
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - 0.1005
      - 0.2758
      u_f:
      - 0.0043
      - 0.1232
      dy:
      - 0.049
      - 0.1404
      v:
      - 0.1837
      - 0.7356
      vl:
      - 0.0009
      - 0.2879
  - condition: v-0.80_turn+0.26
    kind: turn
    command:
      v: -0.8
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0449
      heading_error_max: 0.067
      step_duration_error_max: 0.0
      spacing_error_max: 0.0572
      spacing_min: 0.3428
      lateral_error_rms: 0.0338
      lateral_error_rms_lip: 0.0072
      lateral_step_mean: 0.0332
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    - spacing_error_max
    lip:
      dx:
      - -0.2822
      - -0.1058
      u_f:
      - -0.1411
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.8
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.3046
      - -0.0465
      u_f:
      - -0.1478
      - 0.1644
      dy:
      - 0.0009
      - 0.0406
      v:
      - -0.8465
      - 0.1861
      vl:
      - 0.0019
      - 0.0704
  - condition: v-0.60_turn+0.26
    kind: turn
    command:
      v: -0.6
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0292
      heading_error_max: 0.0559
      step_duration_error_max: 0.0
      spacing_error_max: 0.0582
      spacing_min: 0.3418
      lateral_error_rms: 0.0279
      lateral_error_rms_lip: 0.0047
      lateral_step_mean: 0.0275
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    - spacing_error_max
    lip:
      dx:
      - -0.2116
      - -0.1058
      u_f:
      - -0.1058
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.6
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.2354
      - -0.0465
      u_f:
      - -0.1283
      - 0.1644
      dy:
      - 0.0009
      - 0.0339
      v:
      - -0.6303
      - 0.1861
      vl:
      - 0.0019
      - 0.0727
  - condition: v-0.50_turn+0.26
    kind: turn
    command:
      v: -0.5
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0289
      heading_error_max: 0.051
      step_duration_error_max: 0.0
      spacing_error_max: 0.0503
      spacing_min: 0.3497
      lateral_error_rms: 0.0243
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: 0.024
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    - spacing_error_max
    lip:
      dx:
      - -0.1764
      - -0.1058
      u_f:
      - -0.0882
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.5
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.1986
      - -0.0475
      u_f:
      - -0.1107
      - 0.1644
      dy:
      - 0.0018
      - 0.0297
      v:
      - -0.5309
      - 0.1861
      vl:
      - 0.0019
      - 0.0694
  - condition: v-0.40_turn+0.26
    kind: turn
    command:
      v: -0.4
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0295
      heading_error_max: 0.046
      step_duration_error_max: 0.0
      spacing_error_max: 0.0388
      spacing_min: 0.3612
      lateral_error_rms: 0.0202
      lateral_error_rms_lip: 0.0032
      lateral_step_mean: 0.0201
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1411
      - -0.1058
      u_f:
      - -0.0705
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.4
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.1611
      - -0.0486
      u_f:
      - -0.1052
      - 0.1644
      dy:
      - 0.0028
      - 0.0251
      v:
      - -0.439
      - 0.1861
      vl:
      - 0.0019
      - 0.0625
  - condition: v-0.40_turn-0.26
    kind: turn
    command:
      v: -0.4
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0301
      heading_error_max: 0.0474
      step_duration_error_max: 0.0
      spacing_error_max: 0.0292
      spacing_min: 0.3708
      lateral_error_rms: 0.0192
      lateral_error_rms_lip: 0.0046
      lateral_step_mean: -0.0187
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1411
      - -0.1058
      u_f:
      - -0.0705
      - 0.002
      dy:
      - 0.0
      - 0.0
      v:
      - -0.4
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.1718
      - -0.0486
      u_f:
      - -0.1052
      - 0.1644
      dy:
      - 0.0028
      - 0.0214
      v:
      - -0.439
      - 0.1861
      vl:
      - 0.0019
      - 0.0741
  - condition: v-0.40_side+0.10
    kind: combo
    command:
      v: -0.4
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0119
      heading_error_max: 0.0339
      step_duration_error_max: 0.0
      spacing_error_max: 0.014
      spacing_min: 0.286
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0069
      lateral_step_mean: 0.1067
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1411
      - -0.1058
      u_f:
      - -0.0705
      - 0.002
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.4
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - -0.1464
      - -0.0484
      u_f:
      - -0.1043
      - 0.1638
      dy:
      - 0.0526
      - 0.1081
      v:
      - -0.4408
      - 0.1853
      vl:
      - 0.0043
      - 0.31
  - condition: v-0.40_side-0.10
    kind: combo
    command:
      v: -0.4
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0114
      heading_error_max: 0.0338
      step_duration_error_max: 0.0
      spacing_error_max: 0.0203
      spacing_min: 0.2797
      lateral_error_rms: 0.0072
      lateral_error_rms_lip: 0.0072
      lateral_step_mean: -0.1045
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1411
      - -0.1058
      u_f:
      - -0.0705
      - 0.002
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.4
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - -0.1513
      - -0.0487
      u_f:
      - -0.1051
      - 0.1646
      dy:
      - 0.0482
      - 0.1081
      v:
      - -0.4416
      - 0.1866
      vl:
      - 0.0007
      - 0.31
  - condition: v-0.40_turn+0.26_side+0.10
    kind: combo
    command:
      v: -0.4
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0424
      heading_error_max: 0.0487
      step_duration_error_max: 0.0
      spacing_error_max: 0.0594
      spacing_min: 0.2406
      lateral_error_rms: 0.0252
      lateral_error_rms_lip: 0.0098
      lateral_step_mean: 0.1246
      saturation_fraction: 0.0
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - -0.1411
      - -0.1058
      u_f:
      - -0.0705
      - 0.002
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.4
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.2
      dvl: 0.0835
    measured:
      dx:
      - -0.1515
      - -0.0484
      u_f:
      - -0.1043
      - 0.1638
      dy:
      - 0.0526
      - 0.1287
      v:
      - -0.459
      - 0.1853
      vl:
      - 0.0043
      - 0.3115
  - condition: v-0.30_turn+0.26
    kind: turn
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0287
      heading_error_max: 0.0411
      step_duration_error_max: 0.0
      spacing_error_max: 0.0262
      spacing_min: 0.3738
      lateral_error_rms: 0.0153
      lateral_error_rms_lip: 0.0026
      lateral_step_mean: 0.0152
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.1
      dvl: 0.0
    measured:
      dx:
      - -0.1246
      - -0.0294
      u_f:
      - -0.0826
      - 0.1443
      dy:
      - 0.0031
      - 0.0204
      v:
      - -0.3406
      - 0.1854
      vl:
      - 0.0001
      - 0.0517
  - condition: v-0.30_turn-0.26
    kind: turn
    command:
      v: -0.3
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0293
      heading_error_max: 0.0428
      step_duration_error_max: 0.0
      spacing_error_max: 0.0219
      spacing_min: 0.3781
      lateral_error_rms: 0.0145
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: -0.014
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.1
      dvl: 0.0
    measured:
      dx:
      - -0.1346
      - -0.0294
      u_f:
      - -0.0874
      - 0.1443
      dy:
      - 0.0029
      - 0.0169
      v:
      - -0.3406
      - 0.1854
      vl:
      - 0.0012
      - 0.0562
  - condition: v-0.30_side+0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0135
      heading_error_max: 0.0289
      step_duration_error_max: 0.0
      spacing_error_max: 0.011
      spacing_min: 0.2897
      lateral_error_rms: 0.0064
      lateral_error_rms_lip: 0.0064
      lateral_step_mean: 0.106
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.1
      dvl: 0.0835
    measured:
      dx:
      - -0.1096
      - -0.0293
      u_f:
      - -0.0818
      - 0.1438
      dy:
      - 0.0576
      - 0.1082
      v:
      - -0.3399
      - 0.1853
      vl:
      - 0.0039
      - 0.305
  - condition: v-0.30_side-0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.013
      heading_error_max: 0.0287
      step_duration_error_max: 0.0
      spacing_error_max: 0.0176
      spacing_min: 0.2824
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0069
      lateral_step_mean: -0.1043
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.1
      dvl: 0.0835
    measured:
      dx:
      - -0.1147
      - -0.0296
      u_f:
      - -0.0828
      - 0.1447
      dy:
      - 0.0481
      - 0.1082
      v:
      - -0.3436
      - 0.186
      vl:
      - 0.0002
      - 0.3049
  - condition: v-0.30_turn+0.26_side+0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0394
      heading_error_max: 0.0437
      step_duration_error_max: 0.0
      spacing_error_max: 0.0441
      spacing_min: 0.2559
      lateral_error_rms: 0.0207
      lateral_error_rms_lip: 0.0094
      lateral_step_mean: 0.1201
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.1
      dvl: 0.0835
    measured:
      dx:
      - -0.116
      - -0.0293
      u_f:
      - -0.0818
      - 0.1438
      dy:
      - 0.0576
      - 0.1234
      v:
      - -0.3563
      - 0.1853
      vl:
      - 0.0039
      - 0.3078
  - condition: v-0.30_turn+0.26_side-0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.26
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0181
      heading_error_max: 0.0382
      step_duration_error_max: 0.0
      spacing_error_max: 0.0209
      spacing_min: 0.301
      lateral_error_rms: 0.0115
      lateral_error_rms_lip: 0.0056
      lateral_step_mean: -0.0891
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0882
      u_f:
      - -0.0529
      - -0.0166
      dy:
      - 0.0853
      - 0.1
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835
      dv: 0.1
      dvl: 0.0835
    measured:
      dx:
      - -0.1366
      - -0.0296
      u_f:
      - -0.0992
      - 0.1447
      dy:
      - 0.0481
      - 0.0921
      v:
      - -0.3436
      - 0.186
      vl:
      - 0.0002
      - 0.3028
  - condition: v+0.10_from+0.00
    kind: speed_change
    command:
      v: 0.1
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0077
      heading_error_max: 0.0097
      step_duration_error_max: 0.0
      spacing_error_max: 0.0076
      spacing_min: 0.392
      lateral_error_rms: 0.0022
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0229
      jump_lateral_error_rms: 0.0024
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0353
      u_f:
      - -0.0186
      - 0.0363
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.1
      vl:
      - 0.0
      - 0.0
      dv: 0.1
      dvl: 0.0
    measured:
      dx:
      - -0.013
      - 0.0402
      u_f:
      - -0.0191
      - 0.0842
      dy:
      - 0.0003
      - 0.0059
      v:
      - -0.0484
      - 0.1844
      vl:
      - 0.0004
      - 0.0201
  - condition: v+0.70_from+0.60
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.6
    metrics:
      falls: 0
      velocity_rms: 0.0014
      heading_error_max: 0.0187
      step_duration_error_max: 0.0
      spacing_error_max: 0.0032
      spacing_min: 0.3949
      lateral_error_rms: 0.0005
      lateral_error_rms_lip: 0.0005
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0197
      jump_lateral_error_rms: 0.0008
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1421
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1005
      - 0.2683
      u_f:
      - 0.0038
      - 0.1491
      dy:
      - 0.0
      - 0.0045
      v:
      - 0.1834
      - 0.7015
      vl:
      - 0.0003
      - 0.0192
  - condition: v-0.30_from-0.20
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0163
      heading_error_max: 0.0239
      step_duration_error_max: 0.0
      spacing_error_max: 0.0111
      spacing_min: 0.3858
      lateral_error_rms: 0.0029
      lateral_error_rms_lip: 0.0029
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0221
      jump_lateral_error_rms: 0.0026
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0705
      u_f:
      - -0.0715
      - -0.0166
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.1
      dvl: 0.0
    measured:
      dx:
      - -0.1118
      - -0.0104
      u_f:
      - -0.0724
      - 0.1243
      dy:
      - 0.0001
      - 0.0104
      v:
      - -0.3039
      - 0.185
      vl:
      - 0.0003
      - 0.0416
  - condition: v+0.15_from+0.00
    kind: speed_change
    command:
      v: 0.15
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0078
      heading_error_max: 0.0103
      step_duration_error_max: 0.0
      spacing_error_max: 0.0076
      spacing_min: 0.3892
      lateral_error_rms: 0.0023
      lateral_error_rms_lip: 0.0023
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0344
      jump_lateral_error_rms: 0.0028
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0529
      u_f:
      - -0.028
      - 0.0544
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.15
      vl:
      - 0.0
      - 0.0
      dv: 0.15
      dvl: 0.0
    measured:
      dx:
      - -0.013
      - 0.0596
      u_f:
      - -0.0293
      - 0.0842
      dy:
      - 0.0
      - 0.0059
      v:
      - -0.0484
      - 0.1844
      vl:
      - 0.0004
      - 0.0201
  - condition: v+0.70_from+0.55
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.55
    metrics:
      falls: 0
      velocity_rms: 0.0018
      heading_error_max: 0.019
      step_duration_error_max: 0.0
      spacing_error_max: 0.0039
      spacing_min: 0.3937
      lateral_error_rms: 0.0007
      lateral_error_rms_lip: 0.0007
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0299
      jump_lateral_error_rms: 0.0011
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1514
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1009
      - 0.2688
      u_f:
      - 0.0038
      - 0.1591
      dy:
      - 0.0
      - 0.0045
      v:
      - 0.1834
      - 0.702
      vl:
      - 0.0004
      - 0.0193
  - condition: v-0.30_from-0.15
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0144
      heading_error_max: 0.0247
      step_duration_error_max: 0.0
      spacing_error_max: 0.0104
      spacing_min: 0.3808
      lateral_error_rms: 0.0028
      lateral_error_rms_lip: 0.0028
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0332
      jump_lateral_error_rms: 0.0037
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0529
      u_f:
      - -0.0809
      - 0.0015
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.15
      vl:
      - 0.0
      - 0.0
      dv: 0.15
      dvl: 0.0
    measured:
      dx:
      - -0.1126
      - -0.0008
      u_f:
      - -0.083
      - 0.1143
      dy:
      - 0.0002
      - 0.0092
      v:
      - -0.3058
      - 0.1848
      vl:
      - 0.0
      - 0.0361
  - condition: v+0.20_from+0.00
    kind: speed_change
    command:
      v: 0.2
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0079
      heading_error_max: 0.011
      step_duration_error_max: 0.0
      spacing_error_max: 0.0076
      spacing_min: 0.3882
      lateral_error_rms: 0.0023
      lateral_error_rms_lip: 0.0023
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0456
      jump_lateral_error_rms: 0.0031
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0705
      u_f:
      - -0.0373
      - 0.0725
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.013
      - 0.0789
      u_f:
      - -0.0394
      - 0.0842
      dy:
      - 0.0001
      - 0.0059
      v:
      - -0.0484
      - 0.2024
      vl:
      - 0.0004
      - 0.0201
  - condition: v+0.70_from+0.50
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.5
    metrics:
      falls: 0
      velocity_rms: 0.0022
      heading_error_max: 0.0193
      step_duration_error_max: 0.0
      spacing_error_max: 0.0046
      spacing_min: 0.3924
      lateral_error_rms: 0.0009
      lateral_error_rms_lip: 0.0009
      lateral_step_mean: -0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0402
      jump_lateral_error_rms: 0.0014
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1607
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1013
      - 0.2693
      u_f:
      - 0.0038
      - 0.1691
      dy:
      - 0.0002
      - 0.0046
      v:
      - 0.1834
      - 0.7027
      vl:
      - 0.0003
      - 0.0192
  - condition: v-0.30_from-0.10
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0122
      heading_error_max: 0.0255
      step_duration_error_max: 0.0
      spacing_error_max: 0.009
      spacing_min: 0.3762
      lateral_error_rms: 0.0027
      lateral_error_rms_lip: 0.0027
      lateral_step_mean: -0.0004
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0443
      jump_lateral_error_rms: 0.0046
    pass: true
    failed: []
    lip:
      dx:
      - -0.1058
      - -0.0353
      u_f:
      - -0.0902
      - 0.0196
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.1
      vl:
      - 0.0
      - 0.0
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - -0.1134
      - 0.0086
      u_f:
      - -0.0933
      - 0.1042
      dy:
      - 0.0002
      - 0.0079
      v:
      - -0.3077
      - 0.1847
      vl:
      - 0.0
      - 0.04
  - condition: v+0.25_from+0.00
    kind: speed_change
    command:
      v: 0.25
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.008
      heading_error_max: 0.0116
      step_duration_error_max: 0.0
      spacing_error_max: 0.0076
      spacing_min: 0.3866
      lateral_error_rms: 0.0023
      lateral_error_rms_lip: 0.0023
      lateral_step_mean: -0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0566
      jump_lateral_error_rms: 0.0034
    pass: false
    failed:
    - jump_velocity_rms
    lip:
      dx:
      - 0.0
      - 0.0882
      u_f:
      - -0.0466
      - 0.0907
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.25
      vl:
      - 0.0
      - 0.0
      dv: 0.25
      dvl: 0.0
    measured:
      dx:
      - -0.013
      - 0.0983
      u_f:
      - -0.0495
      - 0.0958
      dy:
      - 0.0002
      - 0.0066
      v:
      - -0.0484
      - 0.2528
      vl:
      - 0.0002
      - 0.0216
  - condition: v+0.00_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0084
      heading_error_max: 0.0143
      step_duration_error_max: 0.0
      spacing_error_max: 0.0164
      spacing_min: 0.2693
      lateral_error_rms: 0.0062
      lateral_error_rms_lip: 0.0062
      lateral_step_mean: 0.0773
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0052
      jump_lateral_error_rms: 0.0069
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.0647
      - 0.1
      v:
      - 0.0
      - 0.0
      vl:
      - 0.1834
      - 0.2835
      dv: 0.0
      dvl: 0.1001
    measured:
      dx:
      - -0.0118
      - 0.0275
      u_f:
      - -0.0149
      - 0.0838
      dy:
      - 0.0402
      - 0.1052
      v:
      - -0.0471
      - 0.1841
      vl:
      - 0.0007
      - 0.2894
  - condition: v+0.40_turn+0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0181
      heading_error_max: 0.0318
      step_duration_error_max: 0.0
      spacing_error_max: 0.0203
      spacing_min: 0.2862
      lateral_error_rms: 0.0156
      lateral_error_rms_lip: 0.0056
      lateral_step_mean: 0.0623
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0166
      jump_lateral_error_rms: 0.0071
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0647
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.1834
      - 0.2835
      dv: 0.2
      dvl: 0.1001
    measured:
      dx:
      - 0.102
      - 0.1859
      u_f:
      - 0.0034
      - 0.1224
      dy:
      - 0.0389
      - 0.0861
      v:
      - 0.1829
      - 0.4217
      vl:
      - 0.0003
      - 0.2809
  - condition: v+0.40_turn-0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0158
      heading_error_max: 0.0235
      step_duration_error_max: 0.0
      spacing_error_max: 0.0412
      spacing_min: 0.2423
      lateral_error_rms: 0.0188
      lateral_error_rms_lip: 0.0081
      lateral_step_mean: 0.0946
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0159
      jump_lateral_error_rms: 0.008
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0647
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.1834
      - 0.2835
      dv: 0.2
      dvl: 0.1001
    measured:
      dx:
      - 0.102
      - 0.1688
      u_f:
      - 0.0034
      - 0.0896
      dy:
      - 0.0389
      - 0.1251
      v:
      - 0.1829
      - 0.4261
      vl:
      - 0.0003
      - 0.2856
  - condition: v+0.70_turn+0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0206
      heading_error_max: 0.0413
      step_duration_error_max: 0.0
      spacing_error_max: 0.035
      spacing_min: 0.3
      lateral_error_rms: 0.0301
      lateral_error_rms_lip: 0.0061
      lateral_step_mean: 0.0507
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0177
      jump_lateral_error_rms: 0.0062
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0647
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.1834
      - 0.2835
      dv: 0.2
      dvl: 0.1001
    measured:
      dx:
      - 0.1005
      - 0.2983
      u_f:
      - 0.0034
      - 0.1712
      dy:
      - 0.0337
      - 0.0708
      v:
      - 0.1829
      - 0.7251
      vl:
      - 0.0003
      - 0.3015
  - condition: v+0.70_turn-0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0187
      heading_error_max: 0.0355
      step_duration_error_max: 0.0
      spacing_error_max: 0.0483
      spacing_min: 0.2275
      lateral_error_rms: 0.0331
      lateral_error_rms_lip: 0.0076
      lateral_step_mean: 0.1127
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0176
      jump_lateral_error_rms: 0.0082
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0647
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.1834
      - 0.2835
      dv: 0.2
      dvl: 0.1001
    measured:
      dx:
      - 0.1005
      - 0.2812
      u_f:
      - 0.0034
      - 0.1387
      dy:
      - 0.0388
      - 0.1383
      v:
      - 0.1829
      - 0.7285
      vl:
      - 0.0003
      - 0.2887
  - condition: v+0.00_side+0.10_from+0.03
    kind: side_change
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.1
      side_step_other: 0.0295
    metrics:
      falls: 0
      velocity_rms: 0.0082
      heading_error_max: 0.0149
      step_duration_error_max: 0.0
      spacing_error_max: 0.0108
      spacing_min: 0.245
      lateral_error_rms: 0.0047
      lateral_error_rms_lip: 0.0047
      lateral_step_mean: 0.0534
      saturation_fraction: 0.0
      jump_velocity_rms: 0.007
      jump_lateral_error_rms: 0.0108
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0
      u_f:
      - 0.0
      - 0.0
      dy:
      - 0.0295
      - 0.1
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0836
      - 0.2835
      dv: 0.0
      dvl: 0.1999
    measured:
      dx:
      - -0.0127
      - 0.0274
      u_f:
      - -0.0155
      - 0.0841
      dy:
      - 0.0158
      - 0.1019
      v:
      - -0.0481
      - 0.1843
      vl:
      - 0.0001
      - 0.291
  - condition: v+0.40_turn+0.26_side+0.10_from+0.03
    kind: side_change
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.1
      side_step_other: 0.0295
    metrics:
      falls: 0
      velocity_rms: 0.0179
      heading_error_max: 0.032
      step_duration_error_max: 0.0
      spacing_error_max: 0.0236
      spacing_min: 0.2615
      lateral_error_rms: 0.017
      lateral_error_rms_lip: 0.0063
      lateral_step_mean: 0.0392
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0183
      jump_lateral_error_rms: 0.0114
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0295
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0836
      - 0.2835
      dv: 0.2
      dvl: 0.1999
    measured:
      dx:
      - 0.1021
      - 0.1861
      u_f:
      - 0.0036
      - 0.1213
      dy:
      - 0.0116
      - 0.0835
      v:
      - 0.1832
      - 0.4287
      vl:
      - 0.0003
      - 0.2851
  - condition: v+0.40_turn-0.26_side+0.10_from+0.03
    kind: side_change
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.1
      side_step_other: 0.0295
    metrics:
      falls: 0
      velocity_rms: 0.0167
      heading_error_max: 0.026
      step_duration_error_max: 0.0
      spacing_error_max: 0.0397
      spacing_min: 0.2157
      lateral_error_rms: 0.0178
      lateral_error_rms_lip: 0.0076
      lateral_step_mean: 0.0713
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0204
      jump_lateral_error_rms: 0.0112
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.1411
      u_f:
      - -0.002
      - 0.0705
      dy:
      - 0.0295
      - 0.1
      v:
      - 0.2
      - 0.4
      vl:
      - 0.0836
      - 0.2835
      dv: 0.2
      dvl: 0.1999
    measured:
      dx:
      - 0.1021
      - 0.1711
      u_f:
      - 0.0036
      - 0.096
      dy:
      - 0.0189
      - 0.1222
      v:
      - 0.1832
      - 0.4349
      vl:
      - 0.0003
      - 0.2884
  - condition: v+0.70_turn+0.26_side+0.10_from+0.03
    kind: side_change
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
      side_step_other: 0.0295
    metrics:
      falls: 0
      velocity_rms: 0.0208
      heading_error_max: 0.0418
      step_duration_error_max: 0.0
      spacing_error_max: 0.0403
      spacing_min: 0.2747
      lateral_error_rms: 0.0313
      lateral_error_rms_lip: 0.0073
      lateral_step_mean: 0.0304
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0196
      jump_lateral_error_rms: 0.0119
    pass: true
    failed: []
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0295
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0836
      - 0.2835
      dv: 0.2
      dvl: 0.1999
    measured:
      dx:
      - 0.1006
      - 0.2981
      u_f:
      - 0.0036
      - 0.17
      dy:
      - 0.0007
      - 0.0688
      v:
      - 0.1832
      - 0.7336
      vl:
      - 0.0003
      - 0.3034
  - condition: v+0.70_turn-0.26_side+0.10_from+0.03
    kind: side_change
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.1
      side_step_other: 0.0295
    metrics:
      falls: 0
      velocity_rms: 0.0196
      heading_error_max: 0.0374
      step_duration_error_max: 0.0
      spacing_error_max: 0.052
      spacing_min: 0.1999
      lateral_error_rms: 0.0321
      lateral_error_rms_lip: 0.0073
      lateral_step_mean: 0.0921
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0227
      jump_lateral_error_rms: 0.0118
    pass: false
    failed:
    - spacing_error_max
    lip:
      dx:
      - 0.1058
      - 0.2469
      u_f:
      - -0.002
      - 0.1235
      dy:
      - 0.0295
      - 0.1
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0836
      - 0.2835
      dv: 0.2
      dvl: 0.1999
    measured:
      dx:
      - 0.1006
      - 0.2832
      u_f:
      - 0.0036
      - 0.1496
      dy:
      - 0.0196
      - 0.1358
      v:
      - 0.1832
      - 0.7359
      vl:
      - 0.0003
      - 0.2917
source: szn walk-test --envelope szn_planner/config/robot_envelope.yaml
