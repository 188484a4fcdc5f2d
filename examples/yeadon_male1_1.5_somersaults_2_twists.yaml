# Designed by `salto design --body bodies/yeadon_male1.txt --somersaults 1.5 --twists 2 --flight-time 1.6 --move CB1abduction:180:0 --move CA1adduction:-180:-180` (docs/design.md):
# 1.5 somersaults with 2 twists in 1.6 s of flight; bodies/yeadon_male1.txt; move CB1abduction 180 -> 0 deg (held: CA1adduction -180 deg) in 0.25 s (cosine).
# l = 66.861042025 kg m^2/s; tau1 = 0.000000000, tau2 = 0.250000000, tau3 = 0.709885799, tau4 = 0.250000000, tau5 = 0.390114201 s.
# Checked with salto simulate: somersault error 1.41e-10 rad, twist error 1.96e-09 rad, off the somersault axis 1.94e-09 rad.
name: "Yeadon male1: one arm down from overhead, 1.5 somersaults, 2 twists (designed)"
body:
  yeadon: bodies/yeadon_male1.txt
motion:
  CB1abduction:
    start: 3.141592653589793
    moves:
      - {at: 0, duration: 0.25, to: 0, profile: cosine}
      - {at: 0.9598857985138209, duration: 0.25, to: 3.141592653589793, profile: cosine}
  CA1adduction:
    start: -3.141592653589793
    moves:
      []
takeoff:
  angular_momentum: [0, 66.86104202543514, 0]
duration: 1.6
