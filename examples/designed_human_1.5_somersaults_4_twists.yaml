# Designed by `salto design --body human --somersaults 1.5 --twists 4 --flight-time 1.9 --move right_shoulder_abduction:90:-20 --move left_shoulder_abduction:90:180 --move left_hip_abduction:0:-20` (docs/design.md):
# 1.5 somersaults with 4 twists in 1.9 s of flight; human; move right_shoulder_abduction 90 -> -20 deg, left_shoulder_abduction 90 -> 180 deg, left_hip_abduction 0 -> -20 deg in 0.25 s (cosine).
# l = 67.127424613 kg m^2/s; tau1 = 0.000000000, tau2 = 0.250000000, tau3 = 1.385140265, tau4 = 0.253699204, tau5 = 0.011160531 s (tau4 adjusted).
# Checked with salto simulate: somersault error 3.18e-10 rad, twist error 2.27e-09 rad, off the somersault axis 2.28e-09 rad.
#
# Technique (docs/design.md, "Three and four twists"): the arms of
# designed_human_1.5_somersaults_3_twists.yaml (from a T, the right arm down and across the
# front of the hips, the left arm up overhead) and at the same time the left leg crosses over
# the right (left hip adduction 0 -> 20 degrees, inside the usual 20-30: the legs cross just
# below the knees); after 4 twists arms and leg return. The crossed leg turns the body's long
# principal axis by 6.2 degrees and lowers the twisting shape's smallest principal moment to
# 0.681 kg m^2 (0.826 without it, 0.906 with one arm): 0.331 somersaults per twist while
# twisting (kick limit), tilt up to 15.7 degrees. `salto scan --body human --move
# right_shoulder_abduction:90:-20 --move left_shoulder_abduction:90:180 --move
# left_hip_abduction:0:-20`: 4 twists need at least 1.774 s of flight (inside the paper's
# 1.5 - 2.0 s), l = 63.8 .. 71.9 kg m^2/s for 1.774 - 2.0 s. At every flight time nearly the
# whole dive twists (tau1 + tau5 = 0.011 s here, under 0.14 s down to l = 40).
# This is at the edge of what the model allows: its limbs move in the frontal plane and pass
# through each other. A real crossed leg lies in front of or behind the other: 5 degrees of
# left hip flexion raise the shortest flight to 2.21 s (5 degrees of extension: 1.95 s), and
# 5 or 10 degrees of right shoulder flexion (the arm in front of the hips) to 1.94 or 2.45 s.
# Competition form wants the legs together; real divers also start the twist on the board
# (contact twist), which the designer's take-off L_B = (0, l, 0) leaves out.
name: human, arms from a T and legs crossed, 1.5 somersaults, 4 twists (designed)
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
    start: 1.5707963267948966
    moves:
      - {at: 0, duration: 0.25, to: -0.3490658503988659, profile: cosine}
      - {at: 1.6351402646163558, duration: 0.25369920424180625, to: 1.5707963267948966, profile: cosine}
  left_shoulder_abduction:
    start: 1.5707963267948966
    moves:
      - {at: 0, duration: 0.25, to: 3.141592653589793, profile: cosine}
      - {at: 1.6351402646163558, duration: 0.25369920424180625, to: 1.5707963267948966, profile: cosine}
  left_hip_abduction:
    start: 0
    moves:
      - {at: 0, duration: 0.25, to: -0.3490658503988659, profile: cosine}
      - {at: 1.6351402646163558, duration: 0.25369920424180625, to: 0, profile: cosine}
takeoff:
  angular_momentum: [0, 67.1274246130637, 0]
duration: 1.9
