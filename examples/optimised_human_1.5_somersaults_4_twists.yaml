# Optimised by `salto optimise --body human --somersaults 1.5 --flight-time 1.85 --maximise twists --free right_shoulder_abduction left_shoulder_abduction left_hip_abduction` (docs/optimise.md): maximise twists, 265 evaluations.
# 1.5 somersaults with 4 twists in 1.85 s; moves of 0.200000 s: right_shoulder_abduction 74.676 -> -20.000 deg, left_shoulder_abduction 74.676 -> 180.000 deg, left_hip_abduction 0.000 -> -18.704 deg.
# l = 68.744188911 kg m^2/s; tau1 = 0.000000000, tau2 = 0.200000000, tau3 = 1.400312732, tau4 = 0.203266409, tau5 = 0.046420859 s.
# Checked with salto simulate: somersault error 3.82e-11 rad, twist error 1.83e-10 rad, off the somersault axis 1.83e-10 rad.
name: "1.5 somersaults, 4 twists (optimised: twists)"
body:
  segments:
    - name: trunk
      mass: 31.7258
      com: [0, 0, 0.29332445999999995]
      inertia: [1.2423012441445196, 1.0812399547954736, 0.3298015116932967]
    - name: head
      parent: trunk
      mass: 5.0662
      com: [0, 0, 0.12140142000000001]
      inertia: [0.02744243329252988, 0.029659134109414953, 0.02036190349879019]
      joint:
        origin: [0, 0, 0.6033]
    - name: left_upper_arm
      parent: trunk
      mass: 1.9783
      com: [0, 0, -0.16259724]
      inertia: [0.012751332340096573, 0.011359792668042209, 0.003919042912135068]
      joint:
        origin: [0, 0.1751005747126437, 0.5155]
        coordinates:
          - {name: left_shoulder_abduction, axis: [1, 0, 0]}
          - {name: left_shoulder_flexion, axis: [-0, -1, -0]}
    - name: right_upper_arm
      parent: trunk
      mass: 1.9783
      com: [0, 0, -0.16259724]
      inertia: [0.012751332340096573, 0.011359792668042209, 0.003919042912135068]
      joint:
        origin: [0, -0.1751005747126437, 0.5155]
        coordinates:
          - {name: right_shoulder_abduction, axis: [-1, -0, -0]}
          - {name: right_shoulder_flexion, axis: [-0, -1, -0]}
    - name: left_thigh
      parent: trunk
      mass: 10.3368
      com: [0, 0, -0.1728909]
      inertia: [0.19944096521681548, 0.19944096521681548, 0.04090676239852291]
      joint:
        origin: [0, 0.0882, 0]
        coordinates:
          - {name: left_hip_flexion, axis: [-0, -1, -0]}
          - {name: left_hip_abduction, axis: [1, 0, 0]}
    - name: right_thigh
      parent: trunk
      mass: 10.3368
      com: [0, 0, -0.1728909]
      inertia: [0.19944096521681548, 0.19944096521681548, 0.04090676239852291]
      joint:
        origin: [0, -0.0882, 0]
        coordinates:
          - {name: right_hip_flexion, axis: [-0, -1, -0]}
          - {name: right_hip_abduction, axis: [-1, -0, -0]}
    - name: left_forearm
      parent: left_upper_arm
      mass: 1.1825999999999999
      com: [0, 0, -0.12299485999999998]
      inertia: [0.006513848346648096, 0.00600497532219285, 0.0012519593263399854]
      joint:
        origin: [0, 0, -0.2817]
        coordinates:
          - {name: left_elbow_flexion, axis: [-0, -1, -0]}
    - name: right_forearm
      parent: right_upper_arm
      mass: 1.1825999999999999
      com: [0, 0, -0.12299485999999998]
      inertia: [0.006513848346648096, 0.00600497532219285, 0.0012519593263399854]
      joint:
        origin: [0, 0, -0.2817]
        coordinates:
          - {name: right_elbow_flexion, axis: [-0, -1, -0]}
    - name: left_shank
      parent: left_thigh
      mass: 3.1609
      com: [0, 0, -0.19352060000000001]
      inertia: [0.03871422558801, 0.0369138131592804, 0.0063163278625636]
      joint:
        origin: [0, 0, -0.4222]
        coordinates:
          - {name: left_knee_flexion, axis: [0, 1, 0]}
    - name: right_shank
      parent: right_thigh
      mass: 3.1609
      com: [0, 0, -0.19352060000000001]
      inertia: [0.03871422558801, 0.0369138131592804, 0.0063163278625636]
      joint:
        origin: [0, 0, -0.4222]
        coordinates:
          - {name: right_knee_flexion, axis: [0, 1, 0]}
    - name: left_hand
      parent: left_forearm
      mass: 0.44530000000000003
      com: [0, 0, -0.068098]
      inertia: [0.0008707669900795081, 0.001304927892781888, 0.000532054317840532]
      joint:
        origin: [0, 0, -0.2689]
    - name: right_hand
      parent: right_forearm
      mass: 0.44530000000000003
      com: [0, 0, -0.068098]
      inertia: [0.0008707669900795081, 0.001304927892781888, 0.000532054317840532]
      joint:
        origin: [0, 0, -0.2689]
    - name: left_foot
      parent: left_shank
      mass: 1.0001
      com: [0.05897585, 0, -0.0339495]
      inertia: [0.001024384047521936, 0.003999001850449025, 0.00440033441433249]
      joint:
        origin: [0, 0, -0.434]
    - name: right_foot
      parent: right_shank
      mass: 1.0001
      com: [0.05897585, 0, -0.0339495]
      inertia: [0.001024384047521936, 0.003999001850449025, 0.00440033441433249]
      joint:
        origin: [0, 0, -0.434]
motion:
  right_shoulder_abduction:
    start: 1.3033376578930018
    moves:
      - {at: 0, duration: 0.2, to: -0.3490658503988659, profile: cosine}
      - {at: 1.6003127323189306, duration: 0.20326640869178642, to: 1.3033376578930018, profile: cosine}
  left_shoulder_abduction:
    start: 1.3033376578930018
    moves:
      - {at: 0, duration: 0.2, to: 3.141592653589793, profile: cosine}
      - {at: 1.6003127323189306, duration: 0.20326640869178642, to: 1.3033376578930018, profile: cosine}
  left_hip_abduction:
    start: 0
    moves:
      - {at: 0, duration: 0.2, to: -0.3264451452046445, profile: cosine}
      - {at: 1.6003127323189306, duration: 0.20326640869178642, to: 0, profile: cosine}
takeoff:
  angular_momentum: [0, 68.74418891146865, 0]
duration: 1.85
