# Designed by `salto design --body human --somersaults 1.5 --twists 3 --flight-time 1.7 --move right_shoulder_abduction:90:-20 --move left_shoulder_abduction:90:180` (docs/design.md):
# 1.5 somersaults with 3 twists in 1.7 s of flight; human; move right_shoulder_abduction 90 -> -20 deg, left_shoulder_abduction 90 -> 180 deg in 0.25 s (cosine).
# l = 75.912218333 kg m^2/s; tau1 = 0.000000000, tau2 = 0.250000000, tau3 = 1.125736332, tau4 = 0.250162529, tau5 = 0.074101138 s (tau4 adjusted).
# Checked with salto simulate: somersault error 2.90e-10 rad, twist error 1.93e-09 rad, off the somersault axis 1.96e-09 rad.
#
# Technique (docs/design.md, "Three and four twists"): the layout somersault is done with both
# arms out to the sides (shoulders abducted 90 degrees, a T). In 0.25 s the right arm sweeps
# down and across the front of the hips (abduction 90 -> -20 degrees: 20 degrees of adduction
# past the side, inside the usual 30-50) while the left arm goes up overhead (90 -> 180); after
# 3 twists both arms return to the T and the dive ends in the layout somersault. Both arms turn
# the same way about the forward axis, so their actions add, and the arm across the body puts
# mass near the twist axis: the twisting shape's smallest principal moment is 0.826 kg m^2
# (0.906 with the preset's one-arm technique), the tilt reaches 10.9 degrees and the body makes
# 0.417 somersaults per twist while twisting (kick limit; 0.488 with one arm). `salto scan
# --body human --move right_shoulder_abduction:90:-20 --move left_shoulder_abduction:90:180`:
# 3 twists from 1.12 s of flight on, l = 64.5 .. 86.0 kg m^2/s for 1.5 - 2.0 s.
# The model's arms move in the frontal plane, so the right arm passes through the hips where a
# real arm passes a few centimetres in front of them; 10 degrees of shoulder flexion (the arm in
# front) cost 0.009 somersaults per twist and raise the shortest flight to 1.28 s.
name: "human, arms from a T: right across, left up, 1.5 somersaults, 3 twists (designed)"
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
      - {at: 1.3757363323228722, duration: 0.2501625292502403, to: 1.5707963267948966, profile: cosine}
  left_shoulder_abduction:
    start: 1.5707963267948966
    moves:
      - {at: 0, duration: 0.25, to: 3.141592653589793, profile: cosine}
      - {at: 1.3757363323228722, duration: 0.2501625292502403, to: 1.5707963267948966, profile: cosine}
takeoff:
  angular_momentum: [0, 75.91221833324705, 0]
duration: 1.7
