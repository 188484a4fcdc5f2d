# Designed by `salto design --body bodies/athlete_01.bioMod --somersaults 1.5 --twists 2 --flight-time 1.6 --move RightUpperArm_RotY:180:0 --move LeftUpperArm_RotY:-180:-180` (docs/design.md):
# 1.5 somersaults with 2 twists in 1.6 s of flight; bodies/athlete_01.bioMod; move RightUpperArm_RotY 180 -> 0 deg (held: LeftUpperArm_RotY -180 deg) in 0.25 s (cosine).
# l = 66.025907210 kg m^2/s; tau1 = 0.000000000, tau2 = 0.250000000, tau3 = 0.927331607, tau4 = 0.358308088, tau5 = 0.064360305 s (tau4 adjusted).
# Checked with salto simulate: somersault error 1.56e-10 rad, twist error 5.96e-10 rad, off the somersault axis 6.26e-10 rad.
name: "bioMod athlete 01: one arm down from overhead, 1.5 somersaults, 2 twists (designed)"
body:
  biomod: bodies/athlete_01.bioMod
motion:
  RightUpperArm_RotY:
    start: 3.141592653589793
    moves:
      - {at: 0, duration: 0.25, to: 0, profile: cosine}
      - {at: 1.1773316071706348, duration: 0.3583080877650141, to: 3.141592653589793, profile: cosine}
  LeftUpperArm_RotY:
    start: -3.141592653589793
    moves:
      []
takeoff:
  angular_momentum: [0, 66.02590720952828, 0]
duration: 1.6
