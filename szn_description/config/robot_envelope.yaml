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
- -0.12745612891918132
- 0.198000623186571
velocity_change: 0.4
heading_change: 0.26
lateral_velocity: 0.2835090138174727
lateral_step: 0.10000000000000002
lateral_velocity_change: 0.1
lateral_stop_change: 0.2
lateral_slow_speed: 0.4
lateral_slow_velocity: 0.42526352072620893
lateral_slow_step: 0.15
heading_change_change: 0.26
measured:
  steps_per_row: 30
  criteria: 'every robot target of the walk test (falls == 0, velocity_rms <= 0.05, heading_error_max
    <= 0.05, step_duration_error_max <= 0.02, spacing_error_max <= 0.05, lateral_error_rms <= 0.03, saturation_fraction
    < 0.05; lateral_error_rms and spacing_error_max judged as lateral_error_rms_lip and spacing_error_max_lip,
    the LIP with the start velocity turned into the step frame); rows with jumps: v rms and lateral rms
    also over the 4 touchdowns after each jump (lateral_stop rows: over those of the stop at the change
    bound from the same start)'
  rows:
  - condition: v+0.00
    kind: speed
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0042
      heading_error_max: 0.0087
      step_duration_error_max: 0.0
      spacing_error_max: 0.0068
      spacing_error_max_lip: 0.0068
      spacing_min: 0.397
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
      - -0.0023
      - 0.0401
      u_f:
      - -0.0097
      - 0.0712
      dy:
      - 0.0004
      - 0.0055
      v:
      - -0.026
      - 0.1843
      vl:
      - 0.0006
      - 0.0168
  - condition: v+0.50
    kind: speed
    command:
      v: 0.5
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0031
      heading_error_max: 0.0119
      step_duration_error_max: 0.0
      spacing_error_max: 0.0023
      spacing_error_max_lip: 0.0023
      spacing_min: 0.3977
      lateral_error_rms: 0.0012
      lateral_error_rms_lip: 0.0012
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.1763612356684742
      u_f:
      - -0.0020016319756247054
      - 0.0881806178342371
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
      - 0.1124
      - 0.1949
      u_f:
      - -0.0088
      - 0.0947
      dy:
      - 0.0001
      - 0.0042
      v:
      - 0.1832
      - 0.5103
      vl:
      - 0.0005
      - 0.0223
  - condition: v+1.00
    kind: speed
    command:
      v: 1.0
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0026
      heading_error_max: 0.0268
      step_duration_error_max: 0.0
      spacing_error_max: 0.0055
      spacing_error_max_lip: 0.0055
      spacing_min: 0.3751
      lateral_error_rms: 0.0022
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: -0.0
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.3527224713369484
      u_f:
      - -0.0020016319756247054
      - 0.1763612356684742
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.0
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - 0.1116
      - 0.3861
      u_f:
      - -0.0088
      - 0.1897
      dy:
      - 0.0001
      - 0.007
      v:
      - 0.1832
      - 1.0119
      vl:
      - 0.0005
      - 0.0298
  - condition: v+1.10
    kind: speed
    command:
      v: 1.1
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0044
      heading_error_max: 0.0294
      step_duration_error_max: 0.0
      spacing_error_max: 0.0036
      spacing_error_max_lip: 0.0036
      spacing_min: 0.373
      lateral_error_rms: 0.0027
      lateral_error_rms_lip: 0.0027
      lateral_step_mean: -0.0002
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.38799471847064326
      u_f:
      - -0.0020016319756247054
      - 0.19399735923532166
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.1
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - 0.1116
      - 0.4309
      u_f:
      - -0.0088
      - 0.2145
      dy:
      - 0.0012
      - 0.0074
      v:
      - 0.1832
      - 1.1335
      vl:
      - 0.0005
      - 0.0537
  - condition: v+1.20
    kind: speed
    command:
      v: 1.2
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 1
      velocity_rms: null
      heading_error_max: null
      step_duration_error_max: 0.0
      spacing_error_max: null
      spacing_error_max_lip: null
      spacing_min: 0.3717
      lateral_error_rms: null
      lateral_error_rms_lip: null
      lateral_step_mean: null
      saturation_fraction: 0.0693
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
      - 0.10581674140108453
      - 0.4232669656043381
      u_f:
      - -0.0020016319756247054
      - 0.21163348280216898
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 1.2
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - 0.1116
      - 0.6368
      u_f:
      - -0.0088
      - 0.216
      dy:
      - 0.0008
      - 0.0088
      v:
      - 0.1832
      - 1.7929
      vl:
      - 0.0005
      - 0.1945
  - condition: v-0.10
    kind: speed
    command:
      v: -0.1
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0069
      heading_error_max: 0.0134
      step_duration_error_max: 0.0
      spacing_error_max: 0.0119
      spacing_error_max_lip: 0.0119
      spacing_min: 0.3953
      lateral_error_rms: 0.002
      lateral_error_rms_lip: 0.002
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.03527224713369484
      - -0.03527224713369484
      u_f:
      - -0.01763612356684742
      - -0.01763612356684742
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
      - -0.041
      - 0.0217
      u_f:
      - -0.0316
      - 0.0912
      dy:
      - 0.0001
      - 0.0082
      v:
      - -0.1328
      - 0.1846
      vl:
      - 0.0002
      - 0.0262
  - condition: v-0.20
    kind: speed
    command:
      v: -0.2
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.01
      heading_error_max: 0.0185
      step_duration_error_max: 0.0
      spacing_error_max: 0.0212
      spacing_error_max_lip: 0.0212
      spacing_min: 0.393
      lateral_error_rms: 0.0021
      lateral_error_rms_lip: 0.0021
      lateral_step_mean: 0.0002
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.07054449426738968
      - -0.07054449426738968
      u_f:
      - -0.03527224713369484
      - -0.03527224713369484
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
      - -0.0804
      - 0.0032
      u_f:
      - -0.0548
      - 0.1112
      dy:
      - 0.0006
      - 0.0114
      v:
      - -0.2444
      - 0.1847
      vl:
      - 0.0001
      - 0.0378
  - condition: v-0.30
    kind: speed
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0067
      heading_error_max: 0.0236
      step_duration_error_max: 0.0
      spacing_error_max: 0.017
      spacing_error_max_lip: 0.017
      spacing_min: 0.3902
      lateral_error_rms: 0.0024
      lateral_error_rms_lip: 0.0024
      lateral_step_mean: 0.0005
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.09999999999999998
      dvl: 0.0
    measured:
      dx:
      - -0.1196
      - -0.0154
      u_f:
      - -0.0774
      - 0.1311
      dy:
      - 0.0005
      - 0.0147
      v:
      - -0.3579
      - 0.1853
      vl:
      - 0.0008
      - 0.0506
  - condition: v-0.40
    kind: speed
    command:
      v: -0.4
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0084
      heading_error_max: 0.0283
      step_duration_error_max: 0.0
      spacing_error_max: 0.0143
      spacing_error_max_lip: 0.0143
      spacing_min: 0.3857
      lateral_error_rms: 0.0026
      lateral_error_rms_lip: 0.0026
      lateral_step_mean: 0.0006
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.14108898853477936
      - -0.10581674140108453
      u_f:
      - -0.07054449426738968
      - 0.0020016319756247054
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
      - -0.1583
      - -0.034
      u_f:
      - -0.0993
      - 0.151
      dy:
      - 0.0
      - 0.0185
      v:
      - -0.4684
      - 0.1857
      vl:
      - 0.0014
      - 0.0598
  - condition: v-0.50
    kind: speed
    command:
      v: -0.5
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0064
      heading_error_max: 0.0328
      step_duration_error_max: 0.0
      spacing_error_max: 0.0149
      spacing_error_max_lip: 0.0149
      spacing_min: 0.3851
      lateral_error_rms: 0.0011
      lateral_error_rms_lip: 0.0011
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.1763612356684742
      - -0.10581674140108453
      u_f:
      - -0.0881806178342371
      - 0.0020016319756247054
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
      - -0.1937
      - -0.033
      u_f:
      - -0.1153
      - 0.151
      dy:
      - 0.0
      - 0.0198
      v:
      - -0.5692
      - 0.1857
      vl:
      - 0.0014
      - 0.0707
  - condition: v-0.60
    kind: speed
    command:
      v: -0.6
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0069
      heading_error_max: 0.0378
      step_duration_error_max: 0.0
      spacing_error_max: 0.0159
      spacing_error_max_lip: 0.0159
      spacing_min: 0.3841
      lateral_error_rms: 0.0013
      lateral_error_rms_lip: 0.0013
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.21163348280216904
      - -0.10581674140108453
      u_f:
      - -0.10581674140108449
      - 0.0020016319756247054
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
      - -0.2334
      - -0.0321
      u_f:
      - -0.1314
      - 0.151
      dy:
      - 0.0003
      - 0.0197
      v:
      - -0.67
      - 0.1857
      vl:
      - 0.0014
      - 0.0828
  - condition: v-0.80
    kind: speed
    command:
      v: -0.8
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0059
      heading_error_max: 0.0487
      step_duration_error_max: 0.0
      spacing_error_max: 0.0139
      spacing_error_max_lip: 0.0139
      spacing_min: 0.3688
      lateral_error_rms: 0.0016
      lateral_error_rms_lip: 0.0016
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.2821779770695587
      - -0.10581674140108453
      u_f:
      - -0.14108898853477936
      - 0.0020016319756247054
      dy:
      - 0.0
      - 0.0
      v:
      - -0.8
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - -0.3012
      - -0.0321
      u_f:
      - -0.1485
      - 0.151
      dy:
      - 0.0002
      - 0.0169
      v:
      - -0.8205
      - 0.1857
      vl:
      - 0.0014
      - 0.0835
  - condition: v-1.00
    kind: speed
    command:
      v: -1.0
      dtheta: 0.0
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.004
      heading_error_max: 0.0607
      step_duration_error_max: 0.0
      spacing_error_max: 0.0064
      spacing_error_max_lip: 0.0064
      spacing_min: 0.3764
      lateral_error_rms: 0.0023
      lateral_error_rms_lip: 0.0023
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    lip:
      dx:
      - -0.3527224713369484
      - -0.10581674140108453
      u_f:
      - -0.1763612356684742
      - 0.0020016319756247054
      dy:
      - 0.0
      - 0.0
      v:
      - -1.0
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - -0.3734
      - -0.0321
      u_f:
      - -0.1777
      - 0.151
      dy:
      - 0.0004
      - 0.0169
      v:
      - -1.0136
      - 0.1857
      vl:
      - 0.0014
      - 0.0701
  - condition: v+0.40_turn+0.10
    kind: turn
    command:
      v: 0.4
      dtheta: 0.1
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0057
      heading_error_max: 0.0157
      step_duration_error_max: 0.0
      spacing_error_max: 0.0092
      spacing_error_max_lip: 0.0094
      spacing_min: 0.3908
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: -0.0066
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1649
      u_f:
      - -0.0088
      - 0.0852
      dy:
      - 0.002
      - 0.0092
      v:
      - 0.1832
      - 0.417
      vl:
      - 0.0001
      - 0.0218
  - condition: v+0.40_turn-0.10
    kind: turn
    command:
      v: 0.4
      dtheta: -0.1
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0054
      heading_error_max: 0.0153
      step_duration_error_max: 0.0
      spacing_error_max: 0.0164
      spacing_error_max_lip: 0.0097
      spacing_min: 0.3885
      lateral_error_rms: 0.0072
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0068
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1644
      u_f:
      - -0.0088
      - 0.086
      dy:
      - 0.0002
      - 0.0092
      v:
      - 0.1832
      - 0.4148
      vl:
      - 0.0
      - 0.0218
  - condition: v+0.40_turn+0.15
    kind: turn
    command:
      v: 0.4
      dtheta: 0.15
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0081
      heading_error_max: 0.0194
      step_duration_error_max: 0.0
      spacing_error_max: 0.0131
      spacing_error_max_lip: 0.0139
      spacing_min: 0.3869
      lateral_error_rms: 0.0103
      lateral_error_rms_lip: 0.0028
      lateral_step_mean: -0.0099
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1696
      u_f:
      - -0.0088
      - 0.0913
      dy:
      - 0.0026
      - 0.0133
      v:
      - 0.1832
      - 0.4207
      vl:
      - 0.0001
      - 0.0218
  - condition: v+0.40_turn-0.15
    kind: turn
    command:
      v: 0.4
      dtheta: -0.15
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0076
      heading_error_max: 0.019
      step_duration_error_max: 0.0
      spacing_error_max: 0.0243
      spacing_error_max_lip: 0.0137
      spacing_min: 0.3842
      lateral_error_rms: 0.0106
      lateral_error_rms_lip: 0.0029
      lateral_step_mean: 0.0102
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1684
      u_f:
      - -0.0088
      - 0.0911
      dy:
      - 0.0006
      - 0.0133
      v:
      - 0.1832
      - 0.4181
      vl:
      - 0.0001
      - 0.0272
  - condition: v+0.40_turn+0.20
    kind: turn
    command:
      v: 0.4
      dtheta: 0.2
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0106
      heading_error_max: 0.0233
      step_duration_error_max: 0.0
      spacing_error_max: 0.0172
      spacing_error_max_lip: 0.0166
      spacing_min: 0.3828
      lateral_error_rms: 0.0137
      lateral_error_rms_lip: 0.0035
      lateral_step_mean: -0.0133
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1743
      u_f:
      - -0.0088
      - 0.0972
      dy:
      - 0.0026
      - 0.0175
      v:
      - 0.1832
      - 0.4248
      vl:
      - 0.0001
      - 0.0263
  - condition: v+0.40_turn-0.20
    kind: turn
    command:
      v: 0.4
      dtheta: -0.2
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0099
      heading_error_max: 0.0226
      step_duration_error_max: 0.0
      spacing_error_max: 0.0324
      spacing_error_max_lip: 0.0184
      spacing_min: 0.3819
      lateral_error_rms: 0.0141
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: 0.0136
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1724
      u_f:
      - -0.0088
      - 0.0962
      dy:
      - 0.0008
      - 0.0175
      v:
      - 0.1832
      - 0.4213
      vl:
      - 0.0002
      - 0.0356
  - condition: v+0.40_turn+0.26
    kind: turn
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0139
      heading_error_max: 0.0277
      step_duration_error_max: 0.0
      spacing_error_max: 0.0222
      spacing_error_max_lip: 0.0202
      spacing_min: 0.3778
      lateral_error_rms: 0.0179
      lateral_error_rms_lip: 0.0045
      lateral_step_mean: -0.0173
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1801
      u_f:
      - -0.0088
      - 0.1039
      dy:
      - 0.0026
      - 0.0228
      v:
      - 0.1832
      - 0.4303
      vl:
      - 0.0002
      - 0.0344
  - condition: v+0.40_turn-0.26
    kind: turn
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0129
      heading_error_max: 0.027
      step_duration_error_max: 0.0
      spacing_error_max: 0.0386
      spacing_error_max_lip: 0.0204
      spacing_min: 0.3778
      lateral_error_rms: 0.0183
      lateral_error_rms_lip: 0.0048
      lateral_step_mean: 0.0176
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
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
      - 0.1132
      - 0.1771
      u_f:
      - -0.0088
      - 0.1023
      dy:
      - 0.0011
      - 0.0228
      v:
      - 0.1832
      - 0.4247
      vl:
      - 0.0
      - 0.0437
  - condition: v+0.00_turn+0.26
    kind: turn
    command:
      v: 0.0
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0171
      heading_error_max: 0.0277
      step_duration_error_max: 0.0
      spacing_error_max: 0.0109
      spacing_error_max_lip: 0.0109
      spacing_min: 0.3958
      lateral_error_rms: 0.0035
      lateral_error_rms_lip: 0.0035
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
      - -0.0176
      - 0.0401
      u_f:
      - -0.0265
      - 0.0712
      dy:
      - 0.0004
      - 0.0061
      v:
      - -0.026
      - 0.1843
      vl:
      - 0.0006
      - 0.0209
  - condition: v+0.00_turn-0.26
    kind: turn
    command:
      v: 0.0
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0169
      heading_error_max: 0.0282
      step_duration_error_max: 0.0
      spacing_error_max: 0.0084
      spacing_error_max_lip: 0.0084
      spacing_min: 0.3916
      lateral_error_rms: 0.0034
      lateral_error_rms_lip: 0.0034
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
      - -0.0186
      - 0.0401
      u_f:
      - -0.0281
      - 0.0712
      dy:
      - 0.0004
      - 0.0055
      v:
      - -0.026
      - 0.1843
      vl:
      - 0.0006
      - 0.0168
  - condition: v+0.40_side+0.05
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.05
    metrics:
      falls: 0
      velocity_rms: 0.0031
      heading_error_max: 0.0102
      step_duration_error_max: 0.0
      spacing_error_max: 0.0121
      spacing_error_max_lip: 0.0121
      spacing_min: 0.345
      lateral_error_rms: 0.0032
      lateral_error_rms_lip: 0.0032
      lateral_step_mean: 0.0522
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.05000000000000001
      - 0.05000000000000001
      v:
      - 0.2
      - 0.4
      vl:
      - 0.14175450690873634
      - 0.14175450690873634
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1131
      - 0.1569
      u_f:
      - -0.0091
      - 0.0773
      dy:
      - 0.0309
      - 0.0549
      v:
      - 0.1828
      - 0.4121
      vl:
      - 0.0001
      - 0.146
  - condition: v+0.40_side-0.05
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.05
    metrics:
      falls: 0
      velocity_rms: 0.0025
      heading_error_max: 0.0101
      step_duration_error_max: 0.0
      spacing_error_max: 0.0051
      spacing_error_max_lip: 0.0051
      spacing_min: 0.3449
      lateral_error_rms: 0.0032
      lateral_error_rms_lip: 0.0032
      lateral_step_mean: -0.052
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.05000000000000001
      - 0.05000000000000001
      v:
      - 0.2
      - 0.4
      vl:
      - 0.14175450690873634
      - 0.14175450690873634
      dv: 0.2
      dvl: 0.0
    measured:
      dx:
      - 0.1132
      - 0.1564
      u_f:
      - -0.0085
      - 0.0775
      dy:
      - 0.0224
      - 0.0549
      v:
      - 0.1835
      - 0.4096
      vl:
      - 0.0007
      - 0.1428
  - condition: v+0.40_side+0.10
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0035
      heading_error_max: 0.0121
      step_duration_error_max: 0.0
      spacing_error_max: 0.0233
      spacing_error_max_lip: 0.0233
      spacing_min: 0.2912
      lateral_error_rms: 0.0061
      lateral_error_rms_lip: 0.0061
      lateral_step_mean: 0.1046
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.113
      - 0.1577
      u_f:
      - -0.0095
      - 0.0782
      dy:
      - 0.0572
      - 0.1083
      v:
      - 0.1821
      - 0.4145
      vl:
      - 0.0014
      - 0.2862
  - condition: v+0.40_side-0.10
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0024
      heading_error_max: 0.0117
      step_duration_error_max: 0.0
      spacing_error_max: 0.0101
      spacing_error_max_lip: 0.0101
      spacing_min: 0.2912
      lateral_error_rms: 0.0061
      lateral_error_rms_lip: 0.0061
      lateral_step_mean: -0.1043
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1131
      - 0.1566
      u_f:
      - -0.0082
      - 0.0779
      dy:
      - 0.049
      - 0.1083
      v:
      - 0.1835
      - 0.408
      vl:
      - 0.0008
      - 0.2862
  - condition: v+0.00_side+0.10
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0042
      heading_error_max: 0.0138
      step_duration_error_max: 0.0
      spacing_error_max: 0.0214
      spacing_error_max_lip: 0.0214
      spacing_min: 0.2908
      lateral_error_rms: 0.0063
      lateral_error_rms_lip: 0.0063
      lateral_step_mean: 0.105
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
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.0
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.0022
      - 0.04
      u_f:
      - -0.0074
      - 0.0706
      dy:
      - 0.0589
      - 0.1088
      v:
      - -0.0213
      - 0.1836
      vl:
      - 0.0012
      - 0.2921
  - condition: v+0.00_side-0.10
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0045
      heading_error_max: 0.0138
      step_duration_error_max: 0.0
      spacing_error_max: 0.0104
      spacing_error_max_lip: 0.0104
      spacing_min: 0.2912
      lateral_error_rms: 0.0065
      lateral_error_rms_lip: 0.0065
      lateral_step_mean: -0.1044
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
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.0
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.0036
      - 0.0399
      u_f:
      - -0.0126
      - 0.0717
      dy:
      - 0.0482
      - 0.1088
      v:
      - -0.0353
      - 0.1848
      vl:
      - 0.0009
      - 0.2921
  - condition: v+0.70_turn+0.26
    kind: turn
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0137
      heading_error_max: 0.0372
      step_duration_error_max: 0.0
      spacing_error_max: 0.0401
      spacing_error_max_lip: 0.0093
      spacing_min: 0.365
      lateral_error_rms: 0.0325
      lateral_error_rms_lip: 0.0049
      lateral_step_mean: -0.0322
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - 0.1116
      - 0.2899
      u_f:
      - -0.0088
      - 0.1508
      dy:
      - 0.0017
      - 0.0364
      v:
      - 0.1832
      - 0.728
      vl:
      - 0.0
      - 0.0781
  - condition: v+0.70_turn-0.26
    kind: turn
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0145
      heading_error_max: 0.0378
      step_duration_error_max: 0.0
      spacing_error_max: 0.0546
      spacing_error_max_lip: 0.0229
      spacing_min: 0.3654
      lateral_error_rms: 0.0329
      lateral_error_rms_lip: 0.0035
      lateral_step_mean: 0.0327
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - 0.1116
      - 0.2891
      u_f:
      - -0.0088
      - 0.1529
      dy:
      - 0.0017
      - 0.0364
      v:
      - 0.1832
      - 0.7245
      vl:
      - 0.0005
      - 0.0796
  - condition: v+0.70_side+0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0034
      heading_error_max: 0.0212
      step_duration_error_max: 0.0
      spacing_error_max: 0.009
      spacing_error_max_lip: 0.009
      spacing_min: 0.291
      lateral_error_rms: 0.0059
      lateral_error_rms_lip: 0.0059
      lateral_step_mean: 0.1051
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1115
      - 0.2715
      u_f:
      - -0.0095
      - 0.1325
      dy:
      - 0.0571
      - 0.1074
      v:
      - 0.1821
      - 0.7138
      vl:
      - 0.0014
      - 0.2893
  - condition: v+0.70_side-0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0035
      heading_error_max: 0.0211
      step_duration_error_max: 0.0
      spacing_error_max: 0.0091
      spacing_error_max_lip: 0.0091
      spacing_min: 0.2909
      lateral_error_rms: 0.0059
      lateral_error_rms_lip: 0.0059
      lateral_step_mean: -0.1051
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1115
      - 0.2718
      u_f:
      - -0.0082
      - 0.1323
      dy:
      - 0.0492
      - 0.1074
      v:
      - 0.1835
      - 0.7117
      vl:
      - 0.0008
      - 0.2893
  - condition: v+0.40_turn+0.26_side+0.10
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0132
      heading_error_max: 0.0323
      step_duration_error_max: 0.0
      spacing_error_max: 0.0192
      spacing_error_max_lip: 0.0192
      spacing_min: 0.3092
      lateral_error_rms: 0.0146
      lateral_error_rms_lip: 0.0065
      lateral_step_mean: 0.0858
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.113
      - 0.1879
      u_f:
      - -0.0095
      - 0.1293
      dy:
      - 0.0572
      - 0.0897
      v:
      - 0.1821
      - 0.4184
      vl:
      - 0.0014
      - 0.2867
  - condition: v+0.40_turn+0.26_side-0.10
    kind: combo
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0175
      heading_error_max: 0.023
      step_duration_error_max: 0.0
      spacing_error_max: 0.0326
      spacing_error_max_lip: 0.0194
      spacing_min: 0.2674
      lateral_error_rms: 0.0221
      lateral_error_rms_lip: 0.0086
      lateral_step_mean: -0.1208
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1131
      - 0.1775
      u_f:
      - -0.0082
      - 0.0815
      dy:
      - 0.049
      - 0.1282
      v:
      - 0.1835
      - 0.4609
      vl:
      - 0.0008
      - 0.2855
  - condition: v+0.70_turn+0.26_side+0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0142
      heading_error_max: 0.041
      step_duration_error_max: 0.0
      spacing_error_max: 0.0392
      spacing_error_max_lip: 0.0161
      spacing_min: 0.3117
      lateral_error_rms: 0.0304
      lateral_error_rms_lip: 0.0044
      lateral_step_mean: 0.0697
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1115
      - 0.3024
      u_f:
      - -0.0095
      - 0.1778
      dy:
      - 0.0571
      - 0.0871
      v:
      - 0.1821
      - 0.7219
      vl:
      - 0.0014
      - 0.3276
  - condition: v+0.70_turn+0.26_side-0.10
    kind: combo
    command:
      v: 0.7
      dtheta: 0.26
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0126
      heading_error_max: 0.0336
      step_duration_error_max: 0.0
      spacing_error_max: 0.0498
      spacing_error_max_lip: 0.0197
      spacing_min: 0.2562
      lateral_error_rms: 0.0365
      lateral_error_rms_lip: 0.009
      lateral_step_mean: -0.1358
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1115
      - 0.2872
      u_f:
      - -0.0082
      - 0.133
      dy:
      - 0.0492
      - 0.1406
      v:
      - 0.1835
      - 0.759
      vl:
      - 0.0008
      - 0.2882
  - condition: v-0.80_turn+0.26
    kind: turn
    command:
      v: -0.8
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0354
      heading_error_max: 0.067
      step_duration_error_max: 0.0
      spacing_error_max: 0.0689
      spacing_error_max_lip: 0.0357
      spacing_min: 0.3311
      lateral_error_rms: 0.0342
      lateral_error_rms_lip: 0.0074
      lateral_step_mean: 0.0335
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    lip:
      dx:
      - -0.2821779770695587
      - -0.10581674140108453
      u_f:
      - -0.14108898853477936
      - 0.0020016319756247054
      dy:
      - 0.0
      - 0.0
      v:
      - -0.8
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.20000000000000007
      dvl: 0.0
    measured:
      dx:
      - -0.3096
      - -0.0321
      u_f:
      - -0.1534
      - 0.151
      dy:
      - 0.0004
      - 0.0431
      v:
      - -0.8609
      - 0.1857
      vl:
      - 0.0014
      - 0.1076
  - condition: v-0.60_turn+0.26
    kind: turn
    command:
      v: -0.6
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0246
      heading_error_max: 0.0571
      step_duration_error_max: 0.0
      spacing_error_max: 0.0492
      spacing_error_max_lip: 0.0256
      spacing_min: 0.3508
      lateral_error_rms: 0.0278
      lateral_error_rms_lip: 0.0056
      lateral_step_mean: 0.0272
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    lip:
      dx:
      - -0.21163348280216904
      - -0.10581674140108453
      u_f:
      - -0.10581674140108449
      - 0.0020016319756247054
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
      - -0.2356
      - -0.0321
      u_f:
      - -0.1314
      - 0.151
      dy:
      - 0.0004
      - 0.0352
      v:
      - -0.67
      - 0.1857
      vl:
      - 0.0014
      - 0.089
  - condition: v-0.50_turn+0.26
    kind: turn
    command:
      v: -0.5
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0253
      heading_error_max: 0.0521
      step_duration_error_max: 0.0
      spacing_error_max: 0.0432
      spacing_error_max_lip: 0.0213
      spacing_min: 0.3568
      lateral_error_rms: 0.0241
      lateral_error_rms_lip: 0.0044
      lateral_step_mean: 0.0237
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    lip:
      dx:
      - -0.1763612356684742
      - -0.10581674140108453
      u_f:
      - -0.0881806178342371
      - 0.0020016319756247054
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
      - -0.2013
      - -0.033
      u_f:
      - -0.1153
      - 0.151
      dy:
      - 0.0009
      - 0.0314
      v:
      - -0.5692
      - 0.1857
      vl:
      - 0.0014
      - 0.0767
  - condition: v-0.40_turn+0.26
    kind: turn
    command:
      v: -0.4
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0249
      heading_error_max: 0.0472
      step_duration_error_max: 0.0
      spacing_error_max: 0.0349
      spacing_error_max_lip: 0.0168
      spacing_min: 0.3651
      lateral_error_rms: 0.0202
      lateral_error_rms_lip: 0.0039
      lateral_step_mean: 0.0199
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.14108898853477936
      - -0.10581674140108453
      u_f:
      - -0.07054449426738968
      - 0.0020016319756247054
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
      - -0.1665
      - -0.034
      u_f:
      - -0.0993
      - 0.151
      dy:
      - 0.0011
      - 0.0274
      v:
      - -0.4684
      - 0.1857
      vl:
      - 0.0014
      - 0.0652
  - condition: v-0.40_turn-0.26
    kind: turn
    command:
      v: -0.4
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0261
      heading_error_max: 0.0462
      step_duration_error_max: 0.0
      spacing_error_max: 0.0285
      spacing_error_max_lip: 0.0138
      spacing_min: 0.3715
      lateral_error_rms: 0.0192
      lateral_error_rms_lip: 0.0044
      lateral_step_mean: -0.0187
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.14108898853477936
      - -0.10581674140108453
      u_f:
      - -0.07054449426738968
      - 0.0020016319756247054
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
      - -0.1644
      - -0.034
      u_f:
      - -0.0993
      - 0.151
      dy:
      - 0.0014
      - 0.0216
      v:
      - -0.4684
      - 0.1857
      vl:
      - 0.0014
      - 0.0586
  - condition: v-0.40_side+0.10
    kind: combo
    command:
      v: -0.4
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0115
      heading_error_max: 0.0329
      step_duration_error_max: 0.0
      spacing_error_max: 0.0175
      spacing_error_max_lip: 0.0175
      spacing_min: 0.2825
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0069
      lateral_step_mean: 0.1065
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.14108898853477936
      - -0.10581674140108453
      u_f:
      - -0.07054449426738968
      - 0.0020016319756247054
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.4
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1528
      - -0.0339
      u_f:
      - -0.0917
      - 0.1504
      dy:
      - 0.0518
      - 0.1082
      v:
      - -0.4503
      - 0.1855
      vl:
      - 0.0044
      - 0.3099
  - condition: v-0.40_side-0.10
    kind: combo
    command:
      v: -0.4
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0141
      heading_error_max: 0.033
      step_duration_error_max: 0.0
      spacing_error_max: 0.0114
      spacing_error_max_lip: 0.0114
      spacing_min: 0.2888
      lateral_error_rms: 0.0071
      lateral_error_rms_lip: 0.0071
      lateral_step_mean: -0.1047
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.14108898853477936
      - -0.10581674140108453
      u_f:
      - -0.07054449426738968
      - 0.0020016319756247054
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.4
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1611
      - -0.0341
      u_f:
      - -0.1041
      - 0.1514
      dy:
      - 0.048
      - 0.1081
      v:
      - -0.4833
      - 0.1863
      vl:
      - 0.0004
      - 0.31
  - condition: v-0.40_turn+0.26_side+0.10
    kind: combo
    command:
      v: -0.4
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0356
      heading_error_max: 0.0505
      step_duration_error_max: 0.0
      spacing_error_max: 0.0486
      spacing_error_max_lip: 0.0322
      spacing_min: 0.2514
      lateral_error_rms: 0.0251
      lateral_error_rms_lip: 0.0099
      lateral_step_mean: 0.1245
      saturation_fraction: 0.0
    pass: false
    failed:
    - heading_error_max
    lip:
      dx:
      - -0.14108898853477936
      - -0.10581674140108453
      u_f:
      - -0.07054449426738968
      - 0.0020016319756247054
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.4
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1588
      - -0.0339
      u_f:
      - -0.0917
      - 0.1504
      dy:
      - 0.0518
      - 0.1284
      v:
      - -0.4562
      - 0.1855
      vl:
      - 0.0044
      - 0.3133
  - condition: v-0.30_turn+0.26
    kind: turn
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0243
      heading_error_max: 0.0423
      step_duration_error_max: 0.0
      spacing_error_max: 0.0245
      spacing_error_max_lip: 0.0147
      spacing_min: 0.3755
      lateral_error_rms: 0.0153
      lateral_error_rms_lip: 0.0034
      lateral_step_mean: 0.015
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.09999999999999998
      dvl: 0.0
    measured:
      dx:
      - -0.1295
      - -0.0154
      u_f:
      - -0.0774
      - 0.1311
      dy:
      - 0.0006
      - 0.0223
      v:
      - -0.3579
      - 0.1853
      vl:
      - 0.0008
      - 0.0555
  - condition: v-0.30_turn-0.26
    kind: turn
    command:
      v: -0.3
      dtheta: -0.26
      side_step: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.025
      heading_error_max: 0.042
      step_duration_error_max: 0.0
      spacing_error_max: 0.0197
      spacing_error_max_lip: 0.0088
      spacing_min: 0.3803
      lateral_error_rms: 0.0146
      lateral_error_rms_lip: 0.0037
      lateral_step_mean: -0.0141
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.09999999999999998
      dvl: 0.0
    measured:
      dx:
      - -0.1288
      - -0.0154
      u_f:
      - -0.0774
      - 0.1311
      dy:
      - 0.0005
      - 0.0171
      v:
      - -0.3579
      - 0.1853
      vl:
      - 0.0008
      - 0.0485
  - condition: v-0.30_side+0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0118
      heading_error_max: 0.028
      step_duration_error_max: 0.0
      spacing_error_max: 0.0155
      spacing_error_max_lip: 0.0155
      spacing_min: 0.2877
      lateral_error_rms: 0.0065
      lateral_error_rms_lip: 0.0065
      lateral_step_mean: 0.1059
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.09999999999999998
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1152
      - -0.0153
      u_f:
      - -0.0716
      - 0.1305
      dy:
      - 0.0566
      - 0.1082
      v:
      - -0.3418
      - 0.1851
      vl:
      - 0.0035
      - 0.3046
  - condition: v-0.30_side-0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.0
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0138
      heading_error_max: 0.028
      step_duration_error_max: 0.0
      spacing_error_max: 0.0101
      spacing_error_max_lip: 0.0101
      spacing_min: 0.291
      lateral_error_rms: 0.0068
      lateral_error_rms_lip: 0.0068
      lateral_step_mean: -0.1044
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.09999999999999998
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1218
      - -0.0154
      u_f:
      - -0.0813
      - 0.1314
      dy:
      - 0.0481
      - 0.1082
      v:
      - -0.3724
      - 0.1859
      vl:
      - 0.0001
      - 0.3046
  - condition: v-0.30_turn+0.26_side+0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0333
      heading_error_max: 0.0455
      step_duration_error_max: 0.0
      spacing_error_max: 0.0364
      spacing_error_max_lip: 0.0244
      spacing_min: 0.2636
      lateral_error_rms: 0.0206
      lateral_error_rms_lip: 0.0096
      lateral_step_mean: 0.12
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.09999999999999998
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1231
      - -0.0153
      u_f:
      - -0.0716
      - 0.1305
      dy:
      - 0.0566
      - 0.1237
      v:
      - -0.3556
      - 0.1851
      vl:
      - 0.0035
      - 0.3079
  - condition: v-0.30_turn+0.26_side-0.10
    kind: combo
    command:
      v: -0.3
      dtheta: 0.26
      side_step: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0168
      heading_error_max: 0.0385
      step_duration_error_max: 0.0
      spacing_error_max: 0.0181
      spacing_error_max_lip: 0.0191
      spacing_min: 0.2962
      lateral_error_rms: 0.0114
      lateral_error_rms_lip: 0.006
      lateral_step_mean: -0.0893
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.09999999999999998
      dvl: 0.08350901381747267
    measured:
      dx:
      - -0.1408
      - -0.0154
      u_f:
      - -0.1025
      - 0.1314
      dy:
      - 0.0481
      - 0.0929
      v:
      - -0.3724
      - 0.1859
      vl:
      - 0.0001
      - 0.3066
  - condition: v+0.10_from+0.00
    kind: speed_change
    command:
      v: 0.1
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0065
      heading_error_max: 0.0097
      step_duration_error_max: 0.0
      spacing_error_max: 0.0068
      spacing_error_max_lip: 0.0068
      spacing_min: 0.3908
      lateral_error_rms: 0.0021
      lateral_error_rms_lip: 0.0021
      lateral_step_mean: 0.0002
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0082
      jump_lateral_error_rms: 0.0024
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.03527224713369484
      u_f:
      - -0.01863693955465977
      - 0.03627306312150719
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
      - -0.0023
      - 0.0411
      u_f:
      - -0.0193
      - 0.0712
      dy:
      - 0.0003
      - 0.0055
      v:
      - -0.026
      - 0.1843
      vl:
      - 0.0006
      - 0.0168
  - condition: v+0.70_from+0.60
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.6
    metrics:
      falls: 0
      velocity_rms: 0.0056
      heading_error_max: 0.0183
      step_duration_error_max: 0.0
      spacing_error_max: 0.0046
      spacing_error_max_lip: 0.0046
      spacing_min: 0.394
      lateral_error_rms: 0.0008
      lateral_error_rms_lip: 0.0008
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0066
      jump_lateral_error_rms: 0.0007
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.1420898045225917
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
      - 0.1116
      - 0.2682
      u_f:
      - -0.0088
      - 0.1489
      dy:
      - 0.0002
      - 0.0046
      v:
      - 0.1832
      - 0.7074
      vl:
      - 0.0005
      - 0.0223
  - condition: v-0.30_from-0.20
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0152
      heading_error_max: 0.0238
      step_duration_error_max: 0.0
      spacing_error_max: 0.0212
      spacing_error_max_lip: 0.0212
      spacing_min: 0.3867
      lateral_error_rms: 0.0029
      lateral_error_rms_lip: 0.0029
      lateral_step_mean: 0.0003
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0099
      jump_lateral_error_rms: 0.0022
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.07054449426738968
      u_f:
      - -0.07154531025520201
      - -0.016635307579035072
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.2
      vl:
      - 0.0
      - 0.0
      dv: 0.09999999999999998
      dvl: 0.0
    measured:
      dx:
      - -0.1123
      - 0.0032
      u_f:
      - -0.0722
      - 0.1112
      dy:
      - 0.0001
      - 0.0114
      v:
      - -0.3117
      - 0.1847
      vl:
      - 0.0001
      - 0.0378
  - condition: v+0.15_from+0.00
    kind: speed_change
    command:
      v: 0.15
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0069
      heading_error_max: 0.0104
      step_duration_error_max: 0.0
      spacing_error_max: 0.0068
      spacing_error_max_lip: 0.0068
      spacing_min: 0.388
      lateral_error_rms: 0.0021
      lateral_error_rms_lip: 0.0021
      lateral_step_mean: 0.0002
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0121
      jump_lateral_error_rms: 0.0027
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.05290837070054226
      u_f:
      - -0.027955409331989655
      - 0.05440959468226078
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
      - -0.0023
      - 0.0606
      u_f:
      - -0.0297
      - 0.0712
      dy:
      - 0.0
      - 0.0055
      v:
      - -0.026
      - 0.1843
      vl:
      - 0.0006
      - 0.0168
  - condition: v+0.70_from+0.55
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.55
    metrics:
      falls: 0
      velocity_rms: 0.0055
      heading_error_max: 0.0185
      step_duration_error_max: 0.0
      spacing_error_max: 0.0061
      spacing_error_max_lip: 0.0061
      spacing_min: 0.3921
      lateral_error_rms: 0.001
      lateral_error_rms_lip: 0.001
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0097
      jump_lateral_error_rms: 0.001
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.15140827429992157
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
      - 0.112
      - 0.2685
      u_f:
      - -0.0088
      - 0.159
      dy:
      - 0.0
      - 0.0042
      v:
      - 0.1832
      - 0.7106
      vl:
      - 0.0001
      - 0.0221
  - condition: v-0.30_from-0.15
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0136
      heading_error_max: 0.0246
      step_duration_error_max: 0.0
      spacing_error_max: 0.0167
      spacing_error_max_lip: 0.0167
      spacing_min: 0.3802
      lateral_error_rms: 0.0028
      lateral_error_rms_lip: 0.0028
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0146
      jump_lateral_error_rms: 0.0031
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.05290837070054226
      u_f:
      - -0.08086378003253189
      - 0.0015012239817185317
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
      - -0.1136
      - 0.0125
      u_f:
      - -0.0827
      - 0.1012
      dy:
      - 0.0003
      - 0.0098
      v:
      - -0.3175
      - 0.1845
      vl:
      - 0.0002
      - 0.0341
  - condition: v+0.20_from+0.00
    kind: speed_change
    command:
      v: 0.2
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0074
      heading_error_max: 0.011
      step_duration_error_max: 0.0
      spacing_error_max: 0.0068
      spacing_error_max_lip: 0.0068
      spacing_min: 0.3859
      lateral_error_rms: 0.0022
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0002
      saturation_fraction: 0.0
      jump_velocity_rms: 0.016
      jump_lateral_error_rms: 0.003
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.07054449426738968
      u_f:
      - -0.03727387910931954
      - 0.07254612624301437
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
      - -0.0023
      - 0.0801
      u_f:
      - -0.0401
      - 0.0784
      dy:
      - 0.0003
      - 0.0055
      v:
      - -0.026
      - 0.212
      vl:
      - 0.0
      - 0.0182
  - condition: v+0.70_from+0.50
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.5
    metrics:
      falls: 0
      velocity_rms: 0.0056
      heading_error_max: 0.0188
      step_duration_error_max: 0.0
      spacing_error_max: 0.0072
      spacing_error_max_lip: 0.0072
      spacing_min: 0.3906
      lateral_error_rms: 0.0011
      lateral_error_rms_lip: 0.0011
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0129
      jump_lateral_error_rms: 0.0013
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.16072674407725146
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
      - 0.1124
      - 0.269
      u_f:
      - -0.0088
      - 0.1691
      dy:
      - 0.0001
      - 0.0042
      v:
      - 0.1832
      - 0.7139
      vl:
      - 0.0002
      - 0.0223
  - condition: v-0.30_from-0.10
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.1
    metrics:
      falls: 0
      velocity_rms: 0.0124
      heading_error_max: 0.0254
      step_duration_error_max: 0.0
      spacing_error_max: 0.0119
      spacing_error_max_lip: 0.0119
      spacing_min: 0.3744
      lateral_error_rms: 0.0029
      lateral_error_rms_lip: 0.0029
      lateral_step_mean: -0.0002
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0193
      jump_lateral_error_rms: 0.0039
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.03527224713369484
      u_f:
      - -0.0901822498098618
      - 0.01963775554247212
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.1
      vl:
      - 0.0
      - 0.0
      dv: 0.19999999999999998
      dvl: 0.0
    measured:
      dx:
      - -0.1148
      - 0.0217
      u_f:
      - -0.0932
      - 0.0912
      dy:
      - 0.0001
      - 0.0082
      v:
      - -0.3235
      - 0.1846
      vl:
      - 0.0002
      - 0.0383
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
      heading_error_max: 0.0117
      step_duration_error_max: 0.0
      spacing_error_max: 0.0068
      spacing_error_max_lip: 0.0068
      spacing_min: 0.3837
      lateral_error_rms: 0.0022
      lateral_error_rms_lip: 0.0022
      lateral_step_mean: 0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0196
      jump_lateral_error_rms: 0.0033
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.0881806178342371
      u_f:
      - -0.046592348886649426
      - 0.09068265780376797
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
      - -0.0023
      - 0.0995
      u_f:
      - -0.0504
      - 0.0977
      dy:
      - 0.0002
      - 0.0061
      v:
      - -0.026
      - 0.264
      vl:
      - 0.0003
      - 0.0203
  - condition: v+0.70_from+0.45
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.45
    metrics:
      falls: 0
      velocity_rms: 0.0057
      heading_error_max: 0.019
      step_duration_error_max: 0.0
      spacing_error_max: 0.008
      spacing_error_max_lip: 0.008
      spacing_min: 0.3892
      lateral_error_rms: 0.0013
      lateral_error_rms_lip: 0.0013
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0163
      jump_lateral_error_rms: 0.0016
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.17004521385458135
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.24999999999999994
      dvl: 0.0
    measured:
      dx:
      - 0.1128
      - 0.2695
      u_f:
      - -0.0088
      - 0.1791
      dy:
      - 0.0
      - 0.0042
      v:
      - 0.1832
      - 0.7168
      vl:
      - 0.0001
      - 0.0224
  - condition: v-0.30_from-0.05
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: -0.05
    metrics:
      falls: 0
      velocity_rms: 0.0119
      heading_error_max: 0.0261
      step_duration_error_max: 0.0
      spacing_error_max: 0.0077
      spacing_error_max_lip: 0.0077
      spacing_min: 0.3692
      lateral_error_rms: 0.003
      lateral_error_rms_lip: 0.003
      lateral_step_mean: -0.0004
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0235
      jump_lateral_error_rms: 0.0045
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.01763612356684742
      u_f:
      - -0.09950071958719166
      - 0.037774287103225716
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - -0.05
      vl:
      - 0.0
      - 0.0
      dv: 0.25
      dvl: 0.0
    measured:
      dx:
      - -0.1156
      - 0.0309
      u_f:
      - -0.1036
      - 0.0812
      dy:
      - 0.0006
      - 0.0083
      v:
      - -0.3282
      - 0.1844
      vl:
      - 0.0004
      - 0.0418
  - condition: v+0.30_from+0.00
    kind: speed_change
    command:
      v: 0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0087
      heading_error_max: 0.0123
      step_duration_error_max: 0.0
      spacing_error_max: 0.0068
      spacing_error_max_lip: 0.0068
      spacing_min: 0.3831
      lateral_error_rms: 0.0023
      lateral_error_rms_lip: 0.0023
      lateral_step_mean: -0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0231
      jump_lateral_error_rms: 0.0036
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.10581674140108452
      u_f:
      - -0.05591081866397931
      - 0.10881918936452156
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.3
      vl:
      - 0.0
      - 0.0
      dv: 0.3
      dvl: 0.0
    measured:
      dx:
      - -0.0023
      - 0.1191
      u_f:
      - -0.0607
      - 0.117
      dy:
      - 0.0001
      - 0.007
      v:
      - -0.026
      - 0.3166
      vl:
      - 0.0001
      - 0.0219
  - condition: v+0.70_from+0.40
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.4
    metrics:
      falls: 0
      velocity_rms: 0.0059
      heading_error_max: 0.0192
      step_duration_error_max: 0.0
      spacing_error_max: 0.0091
      spacing_error_max_lip: 0.0091
      spacing_min: 0.3882
      lateral_error_rms: 0.0014
      lateral_error_rms_lip: 0.0014
      lateral_step_mean: 0.0
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0196
      jump_lateral_error_rms: 0.0018
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.17936368363191124
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.29999999999999993
      dvl: 0.0
    measured:
      dx:
      - 0.1132
      - 0.2701
      u_f:
      - -0.0088
      - 0.1891
      dy:
      - 0.0002
      - 0.0043
      v:
      - 0.1832
      - 0.7194
      vl:
      - 0.0002
      - 0.0218
  - condition: v-0.30_from+0.00
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0123
      heading_error_max: 0.0268
      step_duration_error_max: 0.0
      spacing_error_max: 0.0071
      spacing_error_max_lip: 0.0071
      spacing_min: 0.365
      lateral_error_rms: 0.0032
      lateral_error_rms_lip: 0.0032
      lateral_step_mean: -0.0006
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0275
      jump_lateral_error_rms: 0.0052
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.0
      u_f:
      - -0.10881918936452156
      - 0.05591081866397931
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - 0.0
      vl:
      - 0.0
      - 0.0
      dv: 0.3
      dvl: 0.0
    measured:
      dx:
      - -0.1159
      - 0.0401
      u_f:
      - -0.1138
      - 0.0712
      dy:
      - 0.0004
      - 0.0096
      v:
      - -0.3316
      - 0.1843
      vl:
      - 0.0006
      - 0.0444
  - condition: v+0.35_from+0.00
    kind: speed_change
    command:
      v: 0.35
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0093
      heading_error_max: 0.013
      step_duration_error_max: 0.0
      spacing_error_max: 0.0072
      spacing_error_max_lip: 0.0072
      spacing_min: 0.3819
      lateral_error_rms: 0.0024
      lateral_error_rms_lip: 0.0024
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0265
      jump_lateral_error_rms: 0.0039
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.12345286496793192
      u_f:
      - -0.0652292884413092
      - 0.12695572092527516
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.35
      vl:
      - 0.0
      - 0.0
      dv: 0.35
      dvl: 0.0
    measured:
      dx:
      - -0.0028
      - 0.1386
      u_f:
      - -0.071
      - 0.1361
      dy:
      - 0.0001
      - 0.0077
      v:
      - -0.026
      - 0.3688
      vl:
      - 0.0001
      - 0.0238
  - condition: v+0.70_from+0.35
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.35
    metrics:
      falls: 0
      velocity_rms: 0.006
      heading_error_max: 0.0195
      step_duration_error_max: 0.0
      spacing_error_max: 0.0096
      spacing_error_max_lip: 0.0096
      spacing_min: 0.3874
      lateral_error_rms: 0.0016
      lateral_error_rms_lip: 0.0016
      lateral_step_mean: -0.0001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.023
      jump_lateral_error_rms: 0.002
    pass: true
    failed: []
    lip:
      dx:
      - 0.09699867961766082
      - 0.24690572993586385
      u_f:
      - -0.0035028559573432264
      - 0.1886821534092411
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.35
      dvl: 0.0
    measured:
      dx:
      - 0.1041
      - 0.2708
      u_f:
      - -0.0069
      - 0.1992
      dy:
      - 0.0
      - 0.0046
      v:
      - 0.1834
      - 0.7217
      vl:
      - 0.0001
      - 0.0203
  - condition: v-0.30_from+0.05
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.05
    metrics:
      falls: 0
      velocity_rms: 0.0128
      heading_error_max: 0.0275
      step_duration_error_max: 0.0
      spacing_error_max: 0.0057
      spacing_error_max_lip: 0.0057
      spacing_min: 0.3611
      lateral_error_rms: 0.0034
      lateral_error_rms_lip: 0.0034
      lateral_step_mean: -0.0008
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0315
      jump_lateral_error_rms: 0.0058
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.01763612356684742
      u_f:
      - -0.11813765914185145
      - 0.0740473502247329
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - 0.05
      vl:
      - 0.0
      - 0.0
      dv: 0.35
      dvl: 0.0
    measured:
      dx:
      - -0.1167
      - 0.0493
      u_f:
      - -0.1241
      - 0.0821
      dy:
      - 0.0
      - 0.0103
      v:
      - -0.336
      - 0.1841
      vl:
      - 0.0008
      - 0.0472
  - condition: v+0.40_from+0.00
    kind: speed_change
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.0
    metrics:
      falls: 0
      velocity_rms: 0.0099
      heading_error_max: 0.0137
      step_duration_error_max: 0.0
      spacing_error_max: 0.0083
      spacing_error_max_lip: 0.0083
      spacing_min: 0.3813
      lateral_error_rms: 0.0025
      lateral_error_rms_lip: 0.0025
      lateral_step_mean: -0.0002
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0298
      jump_lateral_error_rms: 0.0041
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.07454775821863908
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.0
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.0
      dv: 0.4
      dvl: 0.0
    measured:
      dx:
      - -0.0034
      - 0.1581
      u_f:
      - -0.0813
      - 0.1553
      dy:
      - 0.0002
      - 0.0084
      v:
      - -0.026
      - 0.421
      vl:
      - 0.0006
      - 0.0259
  - condition: v+0.70_from+0.30
    kind: speed_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.3
    metrics:
      falls: 0
      velocity_rms: 0.0065
      heading_error_max: 0.0198
      step_duration_error_max: 0.0
      spacing_error_max: 0.0107
      spacing_error_max_lip: 0.0107
      spacing_min: 0.3873
      lateral_error_rms: 0.0017
      lateral_error_rms_lip: 0.0017
      lateral_step_mean: -0.0002
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0265
      jump_lateral_error_rms: 0.0023
    pass: true
    failed: []
    lip:
      dx:
      - 0.0881806178342371
      - 0.24690572993586385
      u_f:
      - -0.02163938751809683
      - 0.198000623186571
      dy:
      - 0.0
      - 0.0
      v:
      - 0.2
      - 0.7
      vl:
      - 0.0
      - 0.0
      dv: 0.39999999999999997
      dvl: 0.0
    measured:
      dx:
      - 0.095
      - 0.2714
      u_f:
      - -0.0262
      - 0.2093
      dy:
      - 0.0002
      - 0.0047
      v:
      - 0.1836
      - 0.724
      vl:
      - 0.0
      - 0.0183
  - condition: v-0.30_from+0.10
    kind: speed_change
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.0
      v_other: 0.1
    metrics:
      falls: 0
      velocity_rms: 0.0137
      heading_error_max: 0.0282
      step_duration_error_max: 0.0
      spacing_error_max: 0.0053
      spacing_error_max_lip: 0.0053
      spacing_min: 0.3586
      lateral_error_rms: 0.0036
      lateral_error_rms_lip: 0.0036
      lateral_step_mean: -0.001
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0354
      jump_lateral_error_rms: 0.0063
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.03527224713369484
      u_f:
      - -0.12745612891918132
      - 0.0921838817854865
      dy:
      - 0.0
      - 0.0
      v:
      - -0.3
      - 0.1
      vl:
      - 0.0
      - 0.0
      dv: 0.4
      dvl: 0.0
    measured:
      dx:
      - -0.1172
      - 0.0584
      u_f:
      - -0.1343
      - 0.101
      dy:
      - 0.0003
      - 0.011
      v:
      - -0.3396
      - 0.1841
      vl:
      - 0.0008
      - 0.0488
  - condition: v+0.00_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0065
      heading_error_max: 0.0144
      step_duration_error_max: 0.0
      spacing_error_max: 0.0198
      spacing_error_max_lip: 0.0198
      spacing_min: 0.2683
      lateral_error_rms: 0.0058
      lateral_error_rms_lip: 0.0058
      lateral_step_mean: 0.0773
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0045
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
      - 0.10000000000000002
      v:
      - 0.0
      - 0.0
      vl:
      - 0.18343033193990477
      - 0.2835090138174727
      dv: 0.0
      dvl: 0.10007868187756791
    measured:
      dx:
      - -0.0024
      - 0.0401
      u_f:
      - -0.0082
      - 0.0709
      dy:
      - 0.04
      - 0.1052
      v:
      - -0.0227
      - 0.1839
      vl:
      - 0.0005
      - 0.2893
  - condition: v+0.40_turn+0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0129
      heading_error_max: 0.0316
      step_duration_error_max: 0.0
      spacing_error_max: 0.0174
      spacing_error_max_lip: 0.0114
      spacing_min: 0.2875
      lateral_error_rms: 0.0157
      lateral_error_rms_lip: 0.0056
      lateral_step_mean: 0.0623
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0132
      jump_lateral_error_rms: 0.0072
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.0647
      - 0.10000000000000002
      v:
      - 0.2
      - 0.4
      vl:
      - 0.18343033193990477
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.10007868187756791
    measured:
      dx:
      - 0.1131
      - 0.1859
      u_f:
      - -0.0092
      - 0.1235
      dy:
      - 0.0385
      - 0.0863
      v:
      - 0.1826
      - 0.42
      vl:
      - 0.0006
      - 0.2807
  - condition: v+0.40_turn-0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0164
      heading_error_max: 0.0241
      step_duration_error_max: 0.0
      spacing_error_max: 0.0416
      spacing_error_max_lip: 0.026
      spacing_min: 0.2439
      lateral_error_rms: 0.0189
      lateral_error_rms_lip: 0.008
      lateral_step_mean: 0.0947
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0146
      jump_lateral_error_rms: 0.008
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.0647
      - 0.10000000000000002
      v:
      - 0.2
      - 0.4
      vl:
      - 0.18343033193990477
      - 0.2835090138174727
      dv: 0.2
      dvl: 0.10007868187756791
    measured:
      dx:
      - 0.1131
      - 0.1751
      u_f:
      - -0.0092
      - 0.094
      dy:
      - 0.0385
      - 0.125
      v:
      - 0.1826
      - 0.4327
      vl:
      - 0.0006
      - 0.2842
  - condition: v+0.70_turn+0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.0144
      heading_error_max: 0.0412
      step_duration_error_max: 0.0
      spacing_error_max: 0.0391
      spacing_error_max_lip: 0.0103
      spacing_min: 0.3048
      lateral_error_rms: 0.0306
      lateral_error_rms_lip: 0.006
      lateral_step_mean: 0.0503
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0144
      jump_lateral_error_rms: 0.0062
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.0647
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.18343033193990477
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.10007868187756791
    measured:
      dx:
      - 0.1116
      - 0.2977
      u_f:
      - -0.0092
      - 0.1743
      dy:
      - 0.0335
      - 0.0701
      v:
      - 0.1826
      - 0.7225
      vl:
      - 0.0006
      - 0.3002
  - condition: v+0.70_turn-0.26_side+0.10_from+0.06
    kind: side_change
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.1
      side_step_other: 0.0647
    metrics:
      falls: 0
      velocity_rms: 0.017
      heading_error_max: 0.0357
      step_duration_error_max: 0.0
      spacing_error_max: 0.055
      spacing_error_max_lip: 0.0244
      spacing_min: 0.23
      lateral_error_rms: 0.0335
      lateral_error_rms_lip: 0.007
      lateral_step_mean: 0.1132
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0162
      jump_lateral_error_rms: 0.0083
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.0647
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.18343033193990477
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.10007868187756791
    measured:
      dx:
      - 0.1116
      - 0.2875
      u_f:
      - -0.0092
      - 0.1447
      dy:
      - 0.0384
      - 0.1381
      v:
      - 0.1826
      - 0.7336
      vl:
      - 0.0006
      - 0.288
  - condition: v+0.00_side+0.15
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0088
      heading_error_max: 0.0164
      step_duration_error_max: 0.0
      spacing_error_max: 0.0202
      spacing_error_max_lip: 0.0202
      spacing_min: 0.2373
      lateral_error_rms: 0.0094
      lateral_error_rms_lip: 0.0094
      lateral_step_mean: 0.1581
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
      - 0.10581674140108453
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0019
      - 0.0399
      u_f:
      - -0.0066
      - 0.0703
      dy:
      - 0.0803
      - 0.1624
      v:
      - -0.0205
      - 0.1834
      vl:
      - 0.0029
      - 0.4359
  - condition: v+0.00_side-0.15
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0089
      heading_error_max: 0.0164
      step_duration_error_max: 0.0
      spacing_error_max: 0.0127
      spacing_error_max_lip: 0.0127
      spacing_min: 0.2373
      lateral_error_rms: 0.0093
      lateral_error_rms_lip: 0.0093
      lateral_step_mean: -0.1577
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
      - 0.10581674140108453
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0038
      - 0.0397
      u_f:
      - -0.0136
      - 0.0718
      dy:
      - 0.0703
      - 0.1624
      v:
      - -0.0469
      - 0.185
      vl:
      - 0.0007
      - 0.436
  - condition: v+0.40_side+0.15
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0048
      heading_error_max: 0.0137
      step_duration_error_max: 0.0
      spacing_error_max: 0.0265
      spacing_error_max_lip: 0.0265
      spacing_min: 0.2373
      lateral_error_rms: 0.0092
      lateral_error_rms_lip: 0.0092
      lateral_step_mean: 0.1576
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1128
      - 0.1593
      u_f:
      - -0.0099
      - 0.0801
      dy:
      - 0.0785
      - 0.1616
      v:
      - 0.1814
      - 0.4188
      vl:
      - 0.0028
      - 0.4292
  - condition: v+0.40_side-0.15
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0033
      heading_error_max: 0.0132
      step_duration_error_max: 0.0
      spacing_error_max: 0.0127
      spacing_error_max_lip: 0.0127
      spacing_min: 0.2373
      lateral_error_rms: 0.0091
      lateral_error_rms_lip: 0.0091
      lateral_step_mean: -0.1573
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.113
      - 0.157
      u_f:
      - -0.0081
      - 0.0783
      dy:
      - 0.0709
      - 0.1616
      v:
      - 0.1835
      - 0.4097
      vl:
      - 0.0006
      - 0.4292
  - condition: v+0.40_turn+0.26_side+0.15
    kind: slow_side
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0157
      heading_error_max: 0.0343
      step_duration_error_max: 0.0
      spacing_error_max: 0.0218
      spacing_error_max_lip: 0.0171
      spacing_min: 0.2535
      lateral_error_rms: 0.0128
      lateral_error_rms_lip: 0.0093
      lateral_step_mean: 0.1378
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1128
      - 0.1966
      u_f:
      - -0.0099
      - 0.1419
      dy:
      - 0.0785
      - 0.1426
      v:
      - 0.1814
      - 0.4215
      vl:
      - 0.0028
      - 0.4281
  - condition: v+0.40_turn-0.26_side+0.15
    kind: slow_side
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0179
      heading_error_max: 0.02
      step_duration_error_max: 0.0
      spacing_error_max: 0.0387
      spacing_error_max_lip: 0.0239
      spacing_min: 0.2113
      lateral_error_rms: 0.025
      lateral_error_rms_lip: 0.0112
      lateral_step_mean: 0.1738
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1097
      - 0.175
      u_f:
      - -0.0099
      - 0.0844
      dy:
      - 0.0785
      - 0.1805
      v:
      - 0.1814
      - 0.4586
      vl:
      - 0.0028
      - 0.4295
  - condition: v-0.30_side+0.15
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0156
      heading_error_max: 0.0308
      step_duration_error_max: 0.0
      spacing_error_max: 0.0181
      spacing_error_max_lip: 0.0181
      spacing_min: 0.2319
      lateral_error_rms: 0.0103
      lateral_error_rms_lip: 0.0103
      lateral_step_mean: 0.1594
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.114
      - -0.0155
      u_f:
      - -0.0688
      - 0.1302
      dy:
      - 0.0811
      - 0.1626
      v:
      - -0.3362
      - 0.1847
      vl:
      - 0.0049
      - 0.4481
  - condition: v-0.30_turn+0.26_side+0.15
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0391
      heading_error_max: 0.047
      step_duration_error_max: 0.0
      spacing_error_max: 0.0422
      spacing_error_max_lip: 0.0311
      spacing_min: 0.2078
      lateral_error_rms: 0.0233
      lateral_error_rms_lip: 0.0131
      lateral_step_mean: 0.1722
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1186
      - -0.0155
      u_f:
      - -0.0688
      - 0.1302
      dy:
      - 0.0811
      - 0.1767
      v:
      - -0.3621
      - 0.1847
      vl:
      - 0.0049
      - 0.4454
  - condition: v-0.30_turn-0.26_side+0.15
    kind: slow_side
    command:
      v: -0.3
      dtheta: -0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0126
      heading_error_max: 0.0371
      step_duration_error_max: 0.0
      spacing_error_max: 0.0106
      spacing_error_max_lip: 0.0234
      spacing_min: 0.2428
      lateral_error_rms: 0.0071
      lateral_error_rms_lip: 0.0097
      lateral_step_mean: 0.1433
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1469
      - -0.0155
      u_f:
      - -0.1187
      - 0.1302
      dy:
      - 0.0811
      - 0.1462
      v:
      - -0.3362
      - 0.1847
      vl:
      - 0.0049
      - 0.449
  - condition: v+0.55_turn+0.26_side+0.12
    kind: slow_side
    command:
      v: 0.55
      dtheta: 0.26
      side_step: 0.125
    metrics:
      falls: 0
      velocity_rms: 0.0134
      heading_error_max: 0.038
      step_duration_error_max: 0.0
      spacing_error_max: 0.0233
      spacing_error_max_lip: 0.012
      spacing_min: 0.2901
      lateral_error_rms: 0.0206
      lateral_error_rms_lip: 0.0072
      lateral_step_mean: 0.1046
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.19399735923532163
      u_f:
      - -0.0020016319756247054
      - 0.09699867961766083
      dy:
      - 0.09777224713369484
      - 0.125
      v:
      - 0.2
      - 0.55
      vl:
      - 0.2
      - 0.3543862672718408
      dv: 0.2
      dvl: 0.1543862672718408
    measured:
      dx:
      - 0.1118
      - 0.249
      u_f:
      - -0.0098
      - 0.1587
      dy:
      - 0.0701
      - 0.1092
      v:
      - 0.1816
      - 0.5693
      vl:
      - 0.0023
      - 0.3568
  - condition: v+0.55_turn-0.26_side+0.12
    kind: slow_side
    command:
      v: 0.55
      dtheta: -0.26
      side_step: 0.125
    metrics:
      falls: 0
      velocity_rms: 0.0171
      heading_error_max: 0.0278
      step_duration_error_max: 0.0
      spacing_error_max: 0.0476
      spacing_error_max_lip: 0.0328
      spacing_min: 0.2338
      lateral_error_rms: 0.0304
      lateral_error_rms_lip: 0.0104
      lateral_step_mean: 0.1543
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.19399735923532163
      u_f:
      - -0.0020016319756247054
      - 0.09699867961766083
      dy:
      - 0.09777224713369484
      - 0.125
      v:
      - 0.2
      - 0.55
      vl:
      - 0.2
      - 0.3543862672718408
      dv: 0.2
      dvl: 0.1543862672718408
    measured:
      dx:
      - 0.1118
      - 0.2321
      u_f:
      - -0.0098
      - 0.1134
      dy:
      - 0.0701
      - 0.1607
      v:
      - 0.1816
      - 0.5962
      vl:
      - 0.0023
      - 0.3583
  - condition: v+0.40_turn+0.26_side-0.15
    kind: slow_side
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0185
      heading_error_max: 0.0205
      step_duration_error_max: 0.0
      spacing_error_max: 0.0385
      spacing_error_max_lip: 0.0229
      spacing_min: 0.2115
      lateral_error_rms: 0.0247
      lateral_error_rms_lip: 0.0111
      lateral_step_mean: -0.1734
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1082
      - 0.1772
      u_f:
      - -0.0158
      - 0.0783
      dy:
      - 0.0709
      - 0.1805
      v:
      - 0.1835
      - 0.4767
      vl:
      - 0.0006
      - 0.4295
  - condition: v+0.40_turn-0.26_side-0.15
    kind: slow_side
    command:
      v: 0.4
      dtheta: -0.26
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0182
      heading_error_max: 0.0351
      step_duration_error_max: 0.0
      spacing_error_max: 0.0474
      spacing_error_max_lip: 0.0331
      spacing_min: 0.2535
      lateral_error_rms: 0.0128
      lateral_error_rms_lip: 0.0092
      lateral_step_mean: -0.1378
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.113
      - 0.1996
      u_f:
      - -0.0081
      - 0.1416
      dy:
      - 0.0709
      - 0.1426
      v:
      - 0.1835
      - 0.4271
      vl:
      - 0.0006
      - 0.4281
  - condition: v-0.30_side-0.15
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.0
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0162
      heading_error_max: 0.0308
      step_duration_error_max: 0.0
      spacing_error_max: 0.0135
      spacing_error_max_lip: 0.0135
      spacing_min: 0.2365
      lateral_error_rms: 0.0099
      lateral_error_rms_lip: 0.0099
      lateral_step_mean: -0.1585
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1223
      - -0.0156
      u_f:
      - -0.0823
      - 0.1316
      dy:
      - 0.0703
      - 0.1626
      v:
      - -0.3772
      - 0.1862
      vl:
      - 0.0001
      - 0.4481
  - condition: v-0.30_turn+0.26_side-0.15
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.26
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.009
      heading_error_max: 0.0369
      step_duration_error_max: 0.0
      spacing_error_max: 0.0171
      spacing_error_max_lip: 0.0212
      spacing_min: 0.245
      lateral_error_rms: 0.0081
      lateral_error_rms_lip: 0.009
      lateral_step_mean: -0.1424
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1451
      - -0.0156
      u_f:
      - -0.117
      - 0.1316
      dy:
      - 0.0703
      - 0.1457
      v:
      - -0.3772
      - 0.1862
      vl:
      - 0.0001
      - 0.4442
  - condition: v-0.30_turn-0.26_side-0.15
    kind: slow_side
    command:
      v: -0.3
      dtheta: -0.26
      side_step: -0.15
    metrics:
      falls: 0
      velocity_rms: 0.0435
      heading_error_max: 0.0486
      step_duration_error_max: 0.0
      spacing_error_max: 0.038
      spacing_error_max_lip: 0.0269
      spacing_min: 0.212
      lateral_error_rms: 0.0229
      lateral_error_rms_lip: 0.0128
      lateral_step_mean: -0.1717
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.128
      - -0.0156
      u_f:
      - -0.0823
      - 0.1316
      dy:
      - 0.0703
      - 0.1767
      v:
      - -0.4083
      - 0.1862
      vl:
      - 0.0001
      - 0.4451
  - condition: v+0.55_turn+0.26_side-0.12
    kind: slow_side
    command:
      v: 0.55
      dtheta: 0.26
      side_step: -0.125
    metrics:
      falls: 0
      velocity_rms: 0.018
      heading_error_max: 0.0275
      step_duration_error_max: 0.0
      spacing_error_max: 0.0418
      spacing_error_max_lip: 0.0245
      spacing_min: 0.2339
      lateral_error_rms: 0.0302
      lateral_error_rms_lip: 0.0103
      lateral_step_mean: -0.154
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.19399735923532163
      u_f:
      - -0.0020016319756247054
      - 0.09699867961766083
      dy:
      - 0.09777224713369484
      - 0.125
      v:
      - 0.2
      - 0.55
      vl:
      - 0.2
      - 0.3543862672718408
      dv: 0.2
      dvl: 0.1543862672718408
    measured:
      dx:
      - 0.1118
      - 0.2317
      u_f:
      - -0.0081
      - 0.1037
      dy:
      - 0.0626
      - 0.1607
      v:
      - 0.1835
      - 0.6185
      vl:
      - 0.0007
      - 0.3583
  - condition: v+0.55_turn-0.26_side-0.12
    kind: slow_side
    command:
      v: 0.55
      dtheta: -0.26
      side_step: -0.125
    metrics:
      falls: 0
      velocity_rms: 0.0161
      heading_error_max: 0.0387
      step_duration_error_max: 0.0
      spacing_error_max: 0.0576
      spacing_error_max_lip: 0.0342
      spacing_min: 0.283
      lateral_error_rms: 0.0207
      lateral_error_rms_lip: 0.0075
      lateral_step_mean: -0.1046
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.19399735923532163
      u_f:
      - -0.0020016319756247054
      - 0.09699867961766083
      dy:
      - 0.09777224713369484
      - 0.125
      v:
      - 0.2
      - 0.55
      vl:
      - 0.2
      - 0.3543862672718408
      dv: 0.2
      dvl: 0.1543862672718408
    measured:
      dx:
      - 0.1118
      - 0.2523
      u_f:
      - -0.0081
      - 0.1606
      dy:
      - 0.0626
      - 0.1187
      v:
      - 0.1835
      - 0.5758
      vl:
      - 0.0007
      - 0.3693
  - condition: v+0.00_side+0.15_from+0.11
    kind: side_change
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.15
      side_step_other: 0.1147
    metrics:
      falls: 0
      velocity_rms: 0.0079
      heading_error_max: 0.0172
      step_duration_error_max: 0.0
      spacing_error_max: 0.0214
      spacing_error_max_lip: 0.0214
      spacing_min: 0.2157
      lateral_error_rms: 0.0068
      lateral_error_rms_lip: 0.0068
      lateral_step_mean: 0.1314
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0096
      jump_lateral_error_rms: 0.0091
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
      - 0.09262224713369484
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.12518483884864112
    measured:
      dx:
      - -0.0022
      - 0.04
      u_f:
      - -0.007
      - 0.0705
      dy:
      - 0.0666
      - 0.1586
      v:
      - -0.0206
      - 0.1835
      vl:
      - 0.0018
      - 0.4325
  - condition: v+0.40_turn+0.26_side+0.15_from+0.11
    kind: side_change
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.15
      side_step_other: 0.1147
    metrics:
      falls: 0
      velocity_rms: 0.0152
      heading_error_max: 0.0341
      step_duration_error_max: 0.0
      spacing_error_max: 0.0219
      spacing_error_max_lip: 0.022
      spacing_min: 0.2325
      lateral_error_rms: 0.0149
      lateral_error_rms_lip: 0.007
      lateral_step_mean: 0.1131
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0142
      jump_lateral_error_rms: 0.0092
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.09262224713369484
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.12518483884864112
    measured:
      dx:
      - 0.1129
      - 0.1943
      u_f:
      - -0.0097
      - 0.1377
      dy:
      - 0.0648
      - 0.139
      v:
      - 0.1819
      - 0.4189
      vl:
      - 0.002
      - 0.4226
  - condition: v+0.40_turn-0.26_side+0.15_from+0.11
    kind: side_change
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.15
      side_step_other: 0.1147
    metrics:
      falls: 0
      velocity_rms: 0.0215
      heading_error_max: 0.0218
      step_duration_error_max: 0.0
      spacing_error_max: 0.042
      spacing_error_max_lip: 0.0294
      spacing_min: 0.1917
      lateral_error_rms: 0.0205
      lateral_error_rms_lip: 0.0098
      lateral_step_mean: 0.1457
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0155
      jump_lateral_error_rms: 0.0103
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.09262224713369484
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.12518483884864112
    measured:
      dx:
      - 0.1113
      - 0.1746
      u_f:
      - -0.0097
      - 0.0885
      dy:
      - 0.0648
      - 0.1778
      v:
      - 0.1819
      - 0.4416
      vl:
      - 0.002
      - 0.4266
  - condition: v+0.00_side+0.20
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0169
      heading_error_max: 0.0189
      step_duration_error_max: 0.0
      spacing_error_max: 0.0176
      spacing_error_max_lip: 0.0176
      spacing_min: 0.1824
      lateral_error_rms: 0.0128
      lateral_error_rms_lip: 0.0128
      lateral_step_mean: 0.2108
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
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0016
      - 0.0402
      u_f:
      - -0.0077
      - 0.0703
      dy:
      - 0.079
      - 0.2165
      v:
      - -0.0243
      - 0.1834
      vl:
      - 0.0029
      - 0.5799
  - condition: v+0.00_side-0.20
    kind: side
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0173
      heading_error_max: 0.0192
      step_duration_error_max: 0.0
      spacing_error_max: 0.0175
      spacing_error_max_lip: 0.0175
      spacing_min: 0.1825
      lateral_error_rms: 0.0126
      lateral_error_rms_lip: 0.0126
      lateral_step_mean: -0.2106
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
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.0
      - 0.0
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.004
      - 0.0397
      u_f:
      - -0.0134
      - 0.0718
      dy:
      - 0.0691
      - 0.2164
      v:
      - -0.0497
      - 0.185
      vl:
      - 0.0007
      - 0.5798
  - condition: v+0.40_side+0.20
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.009
      heading_error_max: 0.0148
      step_duration_error_max: 0.0
      spacing_error_max: 0.0197
      spacing_error_max_lip: 0.0197
      spacing_min: 0.1834
      lateral_error_rms: 0.0121
      lateral_error_rms_lip: 0.0121
      lateral_step_mean: 0.2098
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.113
      - 0.1609
      u_f:
      - -0.0099
      - 0.0817
      dy:
      - 0.0773
      - 0.215
      v:
      - 0.1814
      - 0.4222
      vl:
      - 0.0028
      - 0.5728
  - condition: v+0.40_side-0.20
    kind: side
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0082
      heading_error_max: 0.0144
      step_duration_error_max: 0.0
      spacing_error_max: 0.0173
      spacing_error_max_lip: 0.0173
      spacing_min: 0.1834
      lateral_error_rms: 0.0119
      lateral_error_rms_lip: 0.0119
      lateral_step_mean: -0.2096
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.113
      - 0.1583
      u_f:
      - -0.0081
      - 0.0798
      dy:
      - 0.0697
      - 0.215
      v:
      - 0.1835
      - 0.4155
      vl:
      - 0.0006
      - 0.5728
  - condition: v+0.40_turn+0.26_side+0.20
    kind: slow_side
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0201
      heading_error_max: 0.0365
      step_duration_error_max: 0.0
      spacing_error_max: 0.0198
      spacing_error_max_lip: 0.0234
      spacing_min: 0.1981
      lateral_error_rms: 0.0121
      lateral_error_rms_lip: 0.0121
      lateral_step_mean: 0.1893
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.113
      - 0.2061
      u_f:
      - -0.0099
      - 0.1545
      dy:
      - 0.0773
      - 0.1954
      v:
      - 0.1814
      - 0.4267
      vl:
      - 0.0028
      - 0.5677
  - condition: v+0.40_turn-0.26_side+0.20
    kind: slow_side
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0231
      heading_error_max: 0.018
      step_duration_error_max: 0.0
      spacing_error_max: 0.0485
      spacing_error_max_lip: 0.0337
      spacing_min: 0.1515
      lateral_error_rms: 0.0276
      lateral_error_rms_lip: 0.0145
      lateral_step_mean: 0.2261
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1026
      - 0.178
      u_f:
      - -0.0175
      - 0.079
      dy:
      - 0.0773
      - 0.2335
      v:
      - 0.1814
      - 0.488
      vl:
      - 0.0028
      - 0.5761
  - condition: v-0.30_side+0.20
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.0
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.019
      heading_error_max: 0.0336
      step_duration_error_max: 0.0
      spacing_error_max: 0.0193
      spacing_error_max_lip: 0.0193
      spacing_min: 0.1807
      lateral_error_rms: 0.0134
      lateral_error_rms_lip: 0.0134
      lateral_step_mean: 0.2117
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1137
      - -0.0152
      u_f:
      - -0.0707
      - 0.1302
      dy:
      - 0.0797
      - 0.2166
      v:
      - -0.3423
      - 0.1847
      vl:
      - 0.0049
      - 0.5872
  - condition: v-0.30_turn+0.26_side+0.20
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0462
      heading_error_max: 0.0486
      step_duration_error_max: 0.0
      spacing_error_max: 0.0441
      spacing_error_max_lip: 0.0339
      spacing_min: 0.1559
      lateral_error_rms: 0.0253
      lateral_error_rms_lip: 0.0163
      lateral_step_mean: 0.2235
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1154
      - -0.0152
      u_f:
      - -0.0707
      - 0.1302
      dy:
      - 0.0797
      - 0.2298
      v:
      - -0.3733
      - 0.1847
      vl:
      - 0.0049
      - 0.5787
  - condition: v-0.30_turn-0.26_side+0.20
    kind: slow_side
    command:
      v: -0.3
      dtheta: -0.26
      side_step: 0.2
    metrics:
      falls: 0
      velocity_rms: 0.0154
      heading_error_max: 0.0356
      step_duration_error_max: 0.0
      spacing_error_max: 0.0158
      spacing_error_max_lip: 0.0318
      spacing_min: 0.1851
      lateral_error_rms: 0.0054
      lateral_error_rms_lip: 0.0134
      lateral_step_mean: 0.196
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1526
      - -0.0152
      u_f:
      - -0.1333
      - 0.1302
      dy:
      - 0.0797
      - 0.2001
      v:
      - -0.3423
      - 0.1847
      vl:
      - 0.0049
      - 0.5853
  - condition: v+0.55_turn+0.26_side+0.15
    kind: slow_side
    command:
      v: 0.55
      dtheta: 0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0143
      heading_error_max: 0.0388
      step_duration_error_max: 0.0
      spacing_error_max: 0.0224
      spacing_error_max_lip: 0.0145
      spacing_min: 0.263
      lateral_error_rms: 0.02
      lateral_error_rms_lip: 0.0082
      lateral_step_mean: 0.1302
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.19399735923532163
      u_f:
      - -0.0020016319756247054
      - 0.09699867961766083
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.55
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1117
      - 0.2537
      u_f:
      - -0.0099
      - 0.1661
      dy:
      - 0.0784
      - 0.1339
      v:
      - 0.1814
      - 0.5708
      vl:
      - 0.0028
      - 0.4258
  - condition: v+0.55_turn-0.26_side+0.15
    kind: slow_side
    command:
      v: 0.55
      dtheta: -0.26
      side_step: 0.15
    metrics:
      falls: 0
      velocity_rms: 0.0183
      heading_error_max: 0.0268
      step_duration_error_max: 0.0
      spacing_error_max: 0.0449
      spacing_error_max_lip: 0.0281
      spacing_min: 0.2051
      lateral_error_rms: 0.0315
      lateral_error_rms_lip: 0.0116
      lateral_step_mean: 0.1803
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.19399735923532163
      u_f:
      - -0.0020016319756247054
      - 0.09699867961766083
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.55
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1117
      - 0.233
      u_f:
      - -0.0099
      - 0.1109
      dy:
      - 0.0784
      - 0.1868
      v:
      - 0.1814
      - 0.6102
      vl:
      - 0.0028
      - 0.4301
  - condition: v+0.40_turn+0.26_side-0.20
    kind: slow_side
    command:
      v: 0.4
      dtheta: 0.26
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0202
      heading_error_max: 0.0171
      step_duration_error_max: 0.0
      spacing_error_max: 0.0484
      spacing_error_max_lip: 0.0336
      spacing_min: 0.1516
      lateral_error_rms: 0.0273
      lateral_error_rms_lip: 0.0143
      lateral_step_mean: -0.2257
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1034
      - 0.1752
      u_f:
      - -0.0224
      - 0.0763
      dy:
      - 0.0697
      - 0.2335
      v:
      - 0.1835
      - 0.4837
      vl:
      - 0.0006
      - 0.576
  - condition: v+0.40_turn-0.26_side-0.20
    kind: slow_side
    command:
      v: 0.4
      dtheta: -0.26
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0237
      heading_error_max: 0.037
      step_duration_error_max: 0.0
      spacing_error_max: 0.0472
      spacing_error_max_lip: 0.0322
      spacing_min: 0.1981
      lateral_error_rms: 0.0118
      lateral_error_rms_lip: 0.012
      lateral_step_mean: -0.1893
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.113
      - 0.2082
      u_f:
      - -0.0081
      - 0.154
      dy:
      - 0.0697
      - 0.1954
      v:
      - 0.1835
      - 0.4325
      vl:
      - 0.0006
      - 0.5677
  - condition: v-0.30_side-0.20
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.0
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0195
      heading_error_max: 0.0339
      step_duration_error_max: 0.0
      spacing_error_max: 0.0183
      spacing_error_max_lip: 0.0183
      spacing_min: 0.1817
      lateral_error_rms: 0.0131
      lateral_error_rms_lip: 0.0131
      lateral_step_mean: -0.2111
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1222
      - -0.0156
      u_f:
      - -0.0816
      - 0.1316
      dy:
      - 0.0691
      - 0.2166
      v:
      - -0.3793
      - 0.1862
      vl:
      - 0.0001
      - 0.5872
  - condition: v-0.30_turn+0.26_side-0.20
    kind: slow_side
    command:
      v: -0.3
      dtheta: 0.26
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0112
      heading_error_max: 0.0352
      step_duration_error_max: 0.0
      spacing_error_max: 0.0178
      spacing_error_max_lip: 0.0262
      spacing_min: 0.189
      lateral_error_rms: 0.0062
      lateral_error_rms_lip: 0.0128
      lateral_step_mean: -0.1953
      saturation_fraction: 0.0
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1499
      - -0.0156
      u_f:
      - -0.132
      - 0.1316
      dy:
      - 0.0691
      - 0.2001
      v:
      - -0.3793
      - 0.1862
      vl:
      - 0.0001
      - 0.5853
  - condition: v-0.30_turn-0.26_side-0.20
    kind: slow_side
    command:
      v: -0.3
      dtheta: -0.26
      side_step: -0.2
    metrics:
      falls: 0
      velocity_rms: 0.0514
      heading_error_max: 0.0509
      step_duration_error_max: 0.0
      spacing_error_max: 0.0448
      spacing_error_max_lip: 0.0345
      spacing_min: 0.1552
      lateral_error_rms: 0.025
      lateral_error_rms_lip: 0.016
      lateral_step_mean: -0.2232
      saturation_fraction: 0.0
    pass: false
    failed:
    - velocity_rms
    - heading_error_max
    lip:
      dx:
      - -0.10581674140108452
      - -0.0881806178342371
      u_f:
      - -0.052908370700542245
      - -0.016635307579035072
      dy:
      - 0.10581674140108453
      - 0.20000000000000004
      v:
      - -0.3
      - -0.2
      vl:
      - 0.2
      - 0.5670180276349454
      dv: 0.09999999999999998
      dvl: 0.2
    measured:
      dx:
      - -0.1273
      - -0.0156
      u_f:
      - -0.0816
      - 0.1316
      dy:
      - 0.0691
      - 0.2298
      v:
      - -0.4286
      - 0.1862
      vl:
      - 0.0001
      - 0.5788
  - condition: v+0.00_side+0.15_stop0.15
    kind: lateral_stop
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.15
      stop_change: 0.15
      stop:
      - - 0.0
        - 0.2753
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0056
      heading_error_max: 0.0175
      step_duration_error_max: 0.0
      spacing_error_max: 0.0202
      spacing_error_max_lip: 0.0202
      spacing_min: 0.242
      lateral_error_rms: 0.0067
      lateral_error_rms_lip: 0.0067
      lateral_step_mean: 0.0371
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0079
      jump_lateral_error_rms: 0.0227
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
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0019
      - 0.0399
      u_f:
      - -0.0066
      - 0.0703
      dy:
      - 0.0002
      - 0.1556
      v:
      - -0.0205
      - 0.1834
      vl:
      - 0.0014
      - 0.4154
  - condition: v+0.00_side-0.15_stop0.15
    kind: lateral_stop
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.15
      stop_change: 0.15
      stop:
      - - 0.0
        - -0.2753
      - - 0.0
        - -0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0049
      heading_error_max: 0.0163
      step_duration_error_max: 0.0
      spacing_error_max: 0.0193
      spacing_error_max_lip: 0.0193
      spacing_min: 0.213
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0069
      lateral_step_mean: -0.0367
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0049
      jump_lateral_error_rms: 0.0225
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
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0038
      - 0.0397
      u_f:
      - -0.0136
      - 0.0718
      dy:
      - 0.0005
      - 0.152
      v:
      - -0.0469
      - 0.185
      vl:
      - 0.0002
      - 0.4164
  - condition: v+0.70_side+0.10_stop0.15
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.1
      stop_change: 0.15
      stop:
      - - 0.3
        - 0.1335
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0063
      heading_error_max: 0.0212
      step_duration_error_max: 0.0
      spacing_error_max: 0.021
      spacing_error_max_lip: 0.021
      spacing_min: 0.2965
      lateral_error_rms: 0.0059
      lateral_error_rms_lip: 0.0059
      lateral_step_mean: 0.02
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0317
      jump_lateral_error_rms: 0.0185
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.15000901381747267
    measured:
      dx:
      - -0.0078
      - 0.2717
      u_f:
      - -0.0137
      - 0.206
      dy:
      - 0.0007
      - 0.1015
      v:
      - -0.0194
      - 0.7138
      vl:
      - 0.0008
      - 0.2802
  - condition: v+0.40_turn+0.26_side+0.15_stop0.15
    kind: lateral_stop
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.15
      stop_change: 0.15
      stop:
      - - 0.0
        - 0.2753
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0108
      heading_error_max: 0.0343
      step_duration_error_max: 0.0
      spacing_error_max: 0.0218
      spacing_error_max_lip: 0.023
      spacing_min: 0.2614
      lateral_error_rms: 0.01
      lateral_error_rms_lip: 0.0066
      lateral_step_mean: 0.0333
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0399
      jump_lateral_error_rms: 0.0212
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.15
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.4
      dvl: 0.2
    measured:
      dx:
      - -0.0065
      - 0.1887
      u_f:
      - -0.0149
      - 0.2177
      dy:
      - 0.0001
      - 0.1399
      v:
      - -0.0245
      - 0.412
      vl:
      - 0.0013
      - 0.4179
  - condition: v+0.40_turn-0.26_side+0.15_stop0.15
    kind: lateral_stop
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.15
      stop_change: 0.15
      stop:
      - - 0.0
        - 0.2753
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0179
      heading_error_max: 0.02
      step_duration_error_max: 0.0
      spacing_error_max: 0.0375
      spacing_error_max_lip: 0.0252
      spacing_min: 0.2419
      lateral_error_rms: 0.0094
      lateral_error_rms_lip: 0.0085
      lateral_step_mean: 0.04
      saturation_fraction: 0.0
      jump_velocity_rms: 0.023
      jump_lateral_error_rms: 0.0279
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.15
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.4
      dvl: 0.2
    measured:
      dx:
      - -0.0141
      - 0.175
      u_f:
      - -0.0152
      - 0.0844
      dy:
      - 0.0003
      - 0.1682
      v:
      - -0.0576
      - 0.4586
      vl:
      - 0.0018
      - 0.4045
  - condition: v+0.70_turn+0.26_side+0.10_stop0.15
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
      stop_change: 0.15
      stop:
      - - 0.3
        - 0.1335
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0105
      heading_error_max: 0.0405
      step_duration_error_max: 0.0
      spacing_error_max: 0.0392
      spacing_error_max_lip: 0.0296
      spacing_min: 0.3088
      lateral_error_rms: 0.0113
      lateral_error_rms_lip: 0.0053
      lateral_step_mean: 0.0145
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0444
      jump_lateral_error_rms: 0.0105
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.15000901381747267
    measured:
      dx:
      - -0.0061
      - 0.295
      u_f:
      - -0.0095
      - 0.2549
      dy:
      - 0.0002
      - 0.0871
      v:
      - -0.0255
      - 0.7113
      vl:
      - 0.0014
      - 0.3276
  - condition: v+0.70_turn-0.26_side+0.10_stop0.15
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.1
      stop_change: 0.15
      stop:
      - - 0.3
        - 0.1335
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0107
      heading_error_max: 0.0346
      step_duration_error_max: 0.0
      spacing_error_max: 0.054
      spacing_error_max_lip: 0.0239
      spacing_min: 0.2777
      lateral_error_rms: 0.0129
      lateral_error_rms_lip: 0.0084
      lateral_step_mean: 0.0255
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0331
      jump_lateral_error_rms: 0.0284
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.15000901381747267
    measured:
      dx:
      - -0.0152
      - 0.288
      u_f:
      - -0.0215
      - 0.1442
      dy:
      - 0.0003
      - 0.1277
      v:
      - -0.0547
      - 0.7407
      vl:
      - 0.0014
      - 0.2802
  - condition: v-0.30_turn+0.26_side+0.15_stop0.15
    kind: lateral_stop
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.15
      stop_change: 0.15
      stop:
      - - 0.0
        - 0.2753
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0193
      heading_error_max: 0.047
      step_duration_error_max: 0.0
      spacing_error_max: 0.0422
      spacing_error_max_lip: 0.0311
      spacing_min: 0.2078
      lateral_error_rms: 0.0093
      lateral_error_rms_lip: 0.0081
      lateral_step_mean: 0.04
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0261
      jump_lateral_error_rms: 0.0269
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.0
      u_f:
      - -0.10881918936452156
      - 0.0
      dy:
      - 0.0
      - 0.15
      v:
      - -0.3
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.3
      dvl: 0.2
    measured:
      dx:
      - -0.1186
      - 0.0215
      u_f:
      - -0.0688
      - 0.1302
      dy:
      - 0.0005
      - 0.1678
      v:
      - -0.3621
      - 0.1847
      vl:
      - 0.0009
      - 0.4262
  - condition: v-0.30_turn-0.26_side+0.15_stop0.15
    kind: lateral_stop
    command:
      v: -0.3
      dtheta: -0.26
      side_step: 0.15
      stop_change: 0.15
      stop:
      - - 0.0
        - 0.2753
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0148
      heading_error_max: 0.0361
      step_duration_error_max: 0.0
      spacing_error_max: 0.0269
      spacing_error_max_lip: 0.0269
      spacing_min: 0.2428
      lateral_error_rms: 0.0062
      lateral_error_rms_lip: 0.0067
      lateral_step_mean: 0.0348
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0384
      jump_lateral_error_rms: 0.0192
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.0
      u_f:
      - -0.10881918936452156
      - 0.0
      dy:
      - 0.0
      - 0.15
      v:
      - -0.3
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.3
      dvl: 0.2
    measured:
      dx:
      - -0.1365
      - 0.0085
      u_f:
      - -0.1803
      - 0.1302
      dy:
      - 0.0002
      - 0.1462
      v:
      - -0.3362
      - 0.1847
      vl:
      - 0.0016
      - 0.4383
  - condition: v+0.00_side+0.15_stop0.20
    kind: lateral_stop
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.15
      stop_change: 0.2
      stop:
      - - 0.0
        - 0.2253
      - - 0.0
        - 0.0253
      - - 0.0
        - -0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0064
      heading_error_max: 0.0179
      step_duration_error_max: 0.0
      spacing_error_max: 0.0202
      spacing_error_max_lip: 0.0202
      spacing_min: 0.242
      lateral_error_rms: 0.0062
      lateral_error_rms_lip: 0.0062
      lateral_step_mean: 0.0367
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0099
      jump_lateral_error_rms: 0.0232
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
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0022
      - 0.0399
      u_f:
      - -0.0066
      - 0.0703
      dy:
      - 0.0001
      - 0.1561
      v:
      - -0.0211
      - 0.1834
      vl:
      - 0.0009
      - 0.4154
  - condition: v+0.00_side-0.15_stop0.20
    kind: lateral_stop
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.15
      stop_change: 0.2
      stop:
      - - 0.0
        - -0.2253
      - - 0.0
        - -0.0253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0049
      heading_error_max: 0.0163
      step_duration_error_max: 0.0
      spacing_error_max: 0.0229
      spacing_error_max_lip: 0.0229
      spacing_min: 0.2024
      lateral_error_rms: 0.0064
      lateral_error_rms_lip: 0.0064
      lateral_step_mean: -0.0364
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0051
      jump_lateral_error_rms: 0.0234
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
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2
    measured:
      dx:
      - -0.0038
      - 0.0397
      u_f:
      - -0.0136
      - 0.0718
      dy:
      - 0.0005
      - 0.1524
      v:
      - -0.0469
      - 0.185
      vl:
      - 0.0007
      - 0.4162
  - condition: v+0.70_side+0.10_stop0.20
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.1
      stop_change: 0.2
      stop:
      - - 0.3
        - 0.0835
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0062
      heading_error_max: 0.0212
      step_duration_error_max: 0.0
      spacing_error_max: 0.021
      spacing_error_max_lip: 0.021
      spacing_min: 0.2965
      lateral_error_rms: 0.0058
      lateral_error_rms_lip: 0.0058
      lateral_step_mean: 0.0199
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0315
      jump_lateral_error_rms: 0.0187
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.20000901381747266
    measured:
      dx:
      - -0.0076
      - 0.2716
      u_f:
      - -0.0137
      - 0.2057
      dy:
      - 0.0006
      - 0.1019
      v:
      - -0.0199
      - 0.7138
      vl:
      - 0.0001
      - 0.2802
  - condition: v+0.40_turn+0.26_side+0.15_stop0.20
    kind: lateral_stop
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.15
      stop_change: 0.2
      stop:
      - - 0.0
        - 0.2253
      - - 0.0
        - 0.0253
      - - 0.0
        - -0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0111
      heading_error_max: 0.0343
      step_duration_error_max: 0.0
      spacing_error_max: 0.0218
      spacing_error_max_lip: 0.0241
      spacing_min: 0.2614
      lateral_error_rms: 0.0097
      lateral_error_rms_lip: 0.0062
      lateral_step_mean: 0.0329
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0389
      jump_lateral_error_rms: 0.022
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.15
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.4
      dvl: 0.2
    measured:
      dx:
      - -0.0065
      - 0.1887
      u_f:
      - -0.0134
      - 0.2175
      dy:
      - 0.0004
      - 0.1403
      v:
      - -0.0228
      - 0.412
      vl:
      - 0.0007
      - 0.4175
  - condition: v+0.40_turn-0.26_side+0.15_stop0.20
    kind: lateral_stop
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.15
      stop_change: 0.2
      stop:
      - - 0.0
        - 0.2253
      - - 0.0
        - 0.0253
      - - 0.0
        - -0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.018
      heading_error_max: 0.02
      step_duration_error_max: 0.0
      spacing_error_max: 0.0375
      spacing_error_max_lip: 0.0258
      spacing_min: 0.2419
      lateral_error_rms: 0.009
      lateral_error_rms_lip: 0.008
      lateral_step_mean: 0.0396
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0236
      jump_lateral_error_rms: 0.0288
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.15
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.4
      dvl: 0.2
    measured:
      dx:
      - -0.0152
      - 0.175
      u_f:
      - -0.0134
      - 0.0844
      dy:
      - 0.0001
      - 0.1686
      v:
      - -0.0541
      - 0.4586
      vl:
      - 0.0026
      - 0.4057
  - condition: v+0.70_turn+0.26_side+0.10_stop0.20
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
      stop_change: 0.2
      stop:
      - - 0.3
        - 0.0835
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0104
      heading_error_max: 0.0405
      step_duration_error_max: 0.0
      spacing_error_max: 0.0392
      spacing_error_max_lip: 0.0307
      spacing_min: 0.3117
      lateral_error_rms: 0.0112
      lateral_error_rms_lip: 0.0053
      lateral_step_mean: 0.0144
      saturation_fraction: 0.0
      jump_velocity_rms: 0.044
      jump_lateral_error_rms: 0.0096
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.20000901381747266
    measured:
      dx:
      - -0.0059
      - 0.295
      u_f:
      - -0.0095
      - 0.2548
      dy:
      - 0.0001
      - 0.0871
      v:
      - -0.0248
      - 0.7113
      vl:
      - 0.0014
      - 0.3276
  - condition: v+0.70_turn-0.26_side+0.10_stop0.20
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.1
      stop_change: 0.2
      stop:
      - - 0.3
        - 0.0835
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0108
      heading_error_max: 0.0346
      step_duration_error_max: 0.0
      spacing_error_max: 0.054
      spacing_error_max_lip: 0.0239
      spacing_min: 0.2777
      lateral_error_rms: 0.0129
      lateral_error_rms_lip: 0.0083
      lateral_step_mean: 0.0255
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0336
      jump_lateral_error_rms: 0.0289
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.20000901381747266
    measured:
      dx:
      - -0.0153
      - 0.288
      u_f:
      - -0.0217
      - 0.144
      dy:
      - 0.0003
      - 0.1277
      v:
      - -0.0557
      - 0.7407
      vl:
      - 0.0014
      - 0.2802
  - condition: v-0.30_turn+0.26_side+0.15_stop0.20
    kind: lateral_stop
    command:
      v: -0.3
      dtheta: 0.26
      side_step: 0.15
      stop_change: 0.2
      stop:
      - - 0.0
        - 0.2253
      - - 0.0
        - 0.0253
      - - 0.0
        - -0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0194
      heading_error_max: 0.0471
      step_duration_error_max: 0.0
      spacing_error_max: 0.0422
      spacing_error_max_lip: 0.0311
      spacing_min: 0.2078
      lateral_error_rms: 0.0089
      lateral_error_rms_lip: 0.0076
      lateral_step_mean: 0.0396
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0282
      jump_lateral_error_rms: 0.0277
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.0
      u_f:
      - -0.10881918936452156
      - 0.0
      dy:
      - 0.0
      - 0.15
      v:
      - -0.3
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.3
      dvl: 0.2
    measured:
      dx:
      - -0.1186
      - 0.0232
      u_f:
      - -0.0688
      - 0.1302
      dy:
      - 0.0002
      - 0.1682
      v:
      - -0.3621
      - 0.1847
      vl:
      - 0.0018
      - 0.4262
  - condition: v-0.30_turn-0.26_side+0.15_stop0.20
    kind: lateral_stop
    command:
      v: -0.3
      dtheta: -0.26
      side_step: 0.15
      stop_change: 0.2
      stop:
      - - 0.0
        - 0.2253
      - - 0.0
        - 0.0253
      - - 0.0
        - -0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0147
      heading_error_max: 0.0361
      step_duration_error_max: 0.0
      spacing_error_max: 0.0204
      spacing_error_max_lip: 0.0234
      spacing_min: 0.2428
      lateral_error_rms: 0.0057
      lateral_error_rms_lip: 0.0063
      lateral_step_mean: 0.0345
      saturation_fraction: 0.0
      jump_velocity_rms: 0.04
      jump_lateral_error_rms: 0.0188
    pass: true
    failed: []
    lip:
      dx:
      - -0.10581674140108452
      - 0.0
      u_f:
      - -0.10881918936452156
      - 0.0
      dy:
      - 0.0
      - 0.15
      v:
      - -0.3
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.3
      dvl: 0.2
    measured:
      dx:
      - -0.1365
      - 0.009
      u_f:
      - -0.1806
      - 0.1302
      dy:
      - 0.0003
      - 0.1462
      v:
      - -0.3362
      - 0.1847
      vl:
      - 0.0017
      - 0.4383
  - condition: v+0.00_side+0.15_stop0.30
    kind: lateral_stop
    command:
      v: 0.0
      dtheta: 0.0
      side_step: 0.15
      stop_change: 0.3
      stop:
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0065
      heading_error_max: 0.0186
      step_duration_error_max: 0.0
      spacing_error_max: 0.0202
      spacing_error_max_lip: 0.0202
      spacing_min: 0.242
      lateral_error_rms: 0.0072
      lateral_error_rms_lip: 0.0072
      lateral_step_mean: 0.0356
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0128
      jump_lateral_error_rms: 0.0232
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
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2999635207262089
    measured:
      dx:
      - -0.0039
      - 0.0399
      u_f:
      - -0.0066
      - 0.0703
      dy:
      - 0.0005
      - 0.157
      v:
      - -0.0224
      - 0.1834
      vl:
      - 0.0003
      - 0.4154
  - condition: v+0.00_side-0.15_stop0.30
    kind: lateral_stop
    command:
      v: 0.0
      dtheta: 0.0
      side_step: -0.15
      stop_change: 0.3
      stop:
      - - 0.0
        - -0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0048
      heading_error_max: 0.0163
      step_duration_error_max: 0.0
      spacing_error_max: 0.0195
      spacing_error_max_lip: 0.0195
      spacing_min: 0.1812
      lateral_error_rms: 0.0069
      lateral_error_rms_lip: 0.0069
      lateral_step_mean: -0.035
      saturation_fraction: 0.0
      jump_velocity_rms: 0.003
      jump_lateral_error_rms: 0.0242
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
      - 0.15
      v:
      - 0.0
      - 0.0
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.0
      dvl: 0.2999635207262089
    measured:
      dx:
      - -0.0038
      - 0.0397
      u_f:
      - -0.0136
      - 0.0718
      dy:
      - 0.0003
      - 0.1532
      v:
      - -0.0469
      - 0.185
      vl:
      - 0.0007
      - 0.4161
  - condition: v+0.70_side+0.10_stop0.30
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.1
      stop_change: 0.3
      stop:
      - - 0.3
        - 0.0
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0062
      heading_error_max: 0.0212
      step_duration_error_max: 0.0
      spacing_error_max: 0.0214
      spacing_error_max_lip: 0.0214
      spacing_min: 0.2965
      lateral_error_rms: 0.0056
      lateral_error_rms_lip: 0.0056
      lateral_step_mean: 0.0197
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0316
      jump_lateral_error_rms: 0.0194
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.2835090138174727
    measured:
      dx:
      - -0.0071
      - 0.2715
      u_f:
      - -0.0136
      - 0.205
      dy:
      - 0.0003
      - 0.1026
      v:
      - -0.0213
      - 0.7138
      vl:
      - 0.0004
      - 0.2802
  - condition: v+0.40_turn+0.26_side+0.15_stop0.30
    kind: lateral_stop
    command:
      v: 0.4
      dtheta: 0.26
      side_step: 0.15
      stop_change: 0.3
      stop:
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0119
      heading_error_max: 0.0343
      step_duration_error_max: 0.0
      spacing_error_max: 0.0247
      spacing_error_max_lip: 0.0261
      spacing_min: 0.2614
      lateral_error_rms: 0.0098
      lateral_error_rms_lip: 0.0067
      lateral_step_mean: 0.0317
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0384
      jump_lateral_error_rms: 0.0218
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.15
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.4
      dvl: 0.2999635207262089
    measured:
      dx:
      - -0.0056
      - 0.1887
      u_f:
      - -0.0099
      - 0.217
      dy:
      - 0.0006
      - 0.1411
      v:
      - -0.0206
      - 0.412
      vl:
      - 0.0
      - 0.4155
  - condition: v+0.40_turn-0.26_side+0.15_stop0.30
    kind: lateral_stop
    command:
      v: 0.4
      dtheta: -0.26
      side_step: 0.15
      stop_change: 0.3
      stop:
      - - 0.0
        - 0.1253
      - - 0.0
        - 0.0
      judged_steps: 8
    metrics:
      falls: 0
      velocity_rms: 0.0179
      heading_error_max: 0.02
      step_duration_error_max: 0.0
      spacing_error_max: 0.0375
      spacing_error_max_lip: 0.0239
      spacing_min: 0.2419
      lateral_error_rms: 0.01
      lateral_error_rms_lip: 0.0091
      lateral_step_mean: 0.0384
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0249
      jump_lateral_error_rms: 0.029
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.14509225248602875
      dy:
      - 0.0
      - 0.15
      v:
      - 0.0
      - 0.4
      vl:
      - 0.0
      - 0.42526352072620893
      dv: 0.4
      dvl: 0.2999635207262089
    measured:
      dx:
      - -0.0155
      - 0.175
      u_f:
      - -0.0117
      - 0.0844
      dy:
      - 0.0002
      - 0.1695
      v:
      - -0.0458
      - 0.4586
      vl:
      - 0.0019
      - 0.4077
  - condition: v+0.70_turn+0.26_side+0.10_stop0.30
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: 0.26
      side_step: 0.1
      stop_change: 0.3
      stop:
      - - 0.3
        - 0.0
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0102
      heading_error_max: 0.0405
      step_duration_error_max: 0.0
      spacing_error_max: 0.0392
      spacing_error_max_lip: 0.0325
      spacing_min: 0.3117
      lateral_error_rms: 0.0111
      lateral_error_rms_lip: 0.0052
      lateral_step_mean: 0.0143
      saturation_fraction: 0.0
      jump_velocity_rms: 0.043
      jump_lateral_error_rms: 0.0092
    pass: true
    failed: []
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.2835090138174727
    measured:
      dx:
      - -0.0056
      - 0.295
      u_f:
      - -0.0095
      - 0.2545
      dy:
      - 0.0001
      - 0.0871
      v:
      - -0.0233
      - 0.7113
      vl:
      - 0.0014
      - 0.3276
  - condition: v+0.70_turn-0.26_side+0.10_stop0.30
    kind: lateral_stop
    command:
      v: 0.7
      dtheta: -0.26
      side_step: 0.1
      stop_change: 0.3
      stop:
      - - 0.3
        - 0.0
      - - 0.0
        - 0.0
      judged_steps: 6
    metrics:
      falls: 0
      velocity_rms: 0.0108
      heading_error_max: 0.035
      step_duration_error_max: 0.0
      spacing_error_max: 0.054
      spacing_error_max_lip: 0.0279
      spacing_min: 0.2777
      lateral_error_rms: 0.013
      lateral_error_rms_lip: 0.0082
      lateral_step_mean: 0.0254
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0343
      jump_lateral_error_rms: 0.03
    pass: false
    failed:
    - jump_lateral_error_rms
    lip:
      dx:
      - 0.0
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.198000623186571
      dy:
      - 0.0
      - 0.10000000000000002
      v:
      - 0.0
      - 0.7
      vl:
      - 0.0
      - 0.2835090138174727
      dv: 0.39999999999999997
      dvl: 0.2835090138174727
    measured:
      dx:
      - -0.0152
      - 0.288
      u_f:
      - -0.0218
      - 0.1437
      dy:
      - 0.0003
      - 0.1283
      v:
      - -0.0571
      - 0.7407
      vl:
      - 0.0011
      - 0.2802
  - condition: v+0.70_turn+0.00_from+0.26_side+0.10
    kind: turn_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: 0.1
      dtheta_other: 0.26
    metrics:
      falls: 0
      velocity_rms: 0.0112
      heading_error_max: 0.0405
      step_duration_error_max: 0.0
      spacing_error_max: 0.0392
      spacing_error_max_lip: 0.0209
      spacing_min: 0.244
      lateral_error_rms: 0.0196
      lateral_error_rms_lip: 0.0071
      lateral_step_mean: 0.0858
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0232
      jump_lateral_error_rms: 0.0129
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1115
      - 0.303
      u_f:
      - -0.0095
      - 0.1818
      dy:
      - 0.0571
      - 0.1047
      v:
      - 0.1821
      - 0.7297
      vl:
      - 0.0014
      - 0.3528
  - condition: v+0.70_turn+0.00_from+0.26_side-0.10
    kind: turn_change
    command:
      v: 0.7
      dtheta: 0.0
      side_step: -0.1
      dtheta_other: 0.26
    metrics:
      falls: 0
      velocity_rms: 0.0155
      heading_error_max: 0.0337
      step_duration_error_max: 0.0
      spacing_error_max: 0.047
      spacing_error_max_lip: 0.0255
      spacing_min: 0.2536
      lateral_error_rms: 0.0223
      lateral_error_rms_lip: 0.0111
      lateral_step_mean: -0.1199
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0322
      jump_lateral_error_rms: 0.0144
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.24690572993586385
      u_f:
      - -0.0020016319756247054
      - 0.12345286496793194
      dy:
      - 0.08527224713369484
      - 0.10000000000000002
      v:
      - 0.2
      - 0.7
      vl:
      - 0.2
      - 0.2835090138174727
      dv: 0.20000000000000007
      dvl: 0.08350901381747267
    measured:
      dx:
      - 0.1115
      - 0.291
      u_f:
      - -0.0082
      - 0.1427
      dy:
      - 0.0492
      - 0.1354
      v:
      - 0.1835
      - 0.7612
      vl:
      - 0.0008
      - 0.3394
  - condition: v+0.40_turn+0.00_from+0.26_side+0.15
    kind: turn_change
    command:
      v: 0.4
      dtheta: 0.0
      side_step: 0.15
      dtheta_other: 0.26
    metrics:
      falls: 0
      velocity_rms: 0.0151
      heading_error_max: 0.0343
      step_duration_error_max: 0.0
      spacing_error_max: 0.0218
      spacing_error_max_lip: 0.0208
      spacing_min: 0.2099
      lateral_error_rms: 0.0126
      lateral_error_rms_lip: 0.0083
      lateral_step_mean: 0.1445
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0319
      jump_lateral_error_rms: 0.0114
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1128
      - 0.1991
      u_f:
      - -0.0099
      - 0.144
      dy:
      - 0.0785
      - 0.1594
      v:
      - 0.1814
      - 0.4468
      vl:
      - 0.0028
      - 0.4571
  - condition: v+0.40_turn+0.00_from+0.26_side-0.15
    kind: turn_change
    command:
      v: 0.4
      dtheta: 0.0
      side_step: -0.15
      dtheta_other: 0.26
    metrics:
      falls: 0
      velocity_rms: 0.03
      heading_error_max: 0.0205
      step_duration_error_max: 0.0
      spacing_error_max: 0.0423
      spacing_error_max_lip: 0.0267
      spacing_min: 0.1973
      lateral_error_rms: 0.0151
      lateral_error_rms_lip: 0.0106
      lateral_step_mean: -0.1631
      saturation_fraction: 0.0
      jump_velocity_rms: 0.0424
      jump_lateral_error_rms: 0.0128
    pass: true
    failed: []
    lip:
      dx:
      - 0.10581674140108453
      - 0.14108898853477936
      u_f:
      - -0.0020016319756247054
      - 0.07054449426738968
      dy:
      - 0.10581674140108453
      - 0.15
      v:
      - 0.2
      - 0.4
      vl:
      - 0.2
      - 0.42526352072620893
      dv: 0.2
      dvl: 0.2
    measured:
      dx:
      - 0.1036
      - 0.1772
      u_f:
      - -0.017
      - 0.0895
      dy:
      - 0.0709
      - 0.1788
      v:
      - 0.1835
      - 0.4767
      vl:
      - 0.0006
      - 0.4534
source: szn walk-test --envelope szn_description/config/robot_envelope.yaml --envelope-steps 30 --envelope-cap
  speed=0.7 --envelope-cap turn=0.26 --envelope-cap speed_change=0.4 --envelope-cap side=0.1 --envelope-cap
  side_change=0.1 --envelope-cap turn_change=0.26
