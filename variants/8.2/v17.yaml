# Task 8.2, variant 17: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "17"
title: "Load 1 slides down the α-plane, turns wheel 2, whose pin drives connecting rod 3 and slider 4"
picture: >-
  Load 1 slides down a rough plane inclined at α = 60° (left of wheel 2). Its thread runs up
  parallel to the plane and is wound on the rim of wheel 2 (radius R2, radius of gyration i2,
  fixed axis O). A pin A on the rim of wheel 2 carries the connecting rod 3 (a thin homogeneous rod
  AB of length l), whose end B is the slider 4 in a smooth horizontal guide through O, to the right
  of the wheel. Initially OA points 54° below the horizontal to the right; when load 1 has moved s,
  wheel 2 has turned by s/R2 = 144° counter-clockwise and OA points straight up.
assumptions:
  - "The crank pin A sits on the rim of wheel 2 (OA = R2); the slider guide is the horizontal line through O."
  - "The rod length l = 3 R2 = 60 cm is not in the table; it changes the answers (a drawing choice, print it)."
  - "The initial crank angle (OA 54° below horizontal) is chosen so that the final position is the book's one: OA vertical, rod 3 in instantaneous translation (v_B = v_A)."
  - "Sliding friction acts on load 1 only (f); the guide of slider 4 is smooth; no rolling friction (variant 17 is not in that list)."
reasoning: >-
  The note makes body 3 a thin homogeneous connecting rod, so the row is a crank-slider: wheel 2
  (R2, i2) is the crank driven by load 1 sliding with friction on the α-plane, and body 4 (m/10, no
  radius) is the slider. s = 0.16π m turns the wheel by 0.8π, so starting 54° below the horizontal
  the crank ends vertical, where v_A = v_B = v1 and ω3 = 0 (as in the worked example): A(s) = m1 +
  m2 i2²/R2² + m3 + m4 = 1.44063 m. Work: m1 g s (sin α − f cos α) = 0.41018 m g·m minus the rise
  of the rod's centre (half of A's rise, (R2 + R2 sin 54°)/2 = 0.18090 m): −0.03618 m g·m, so
  W = 0.37400 m g·m and v1 = √(2W/A) = 2.2569 m/s. a1 comes from dT = dW with the
  position-dependent A(s1) (A(0) = 1.41779 m): a1 = [F − Π' − A' v1²/2]/A = 6.807 m/s² (independent
  numerical check of the closed-form geometry). α and f enter through load 1's force, R2 and i2
  through the crank, m3 and m4 through the rod's and slider's motion.
assumed:
  l: {value: "3*R2", unit: "", why: "rod length AB = 3 R2 = 60 cm: not given; it does not cancel (rod and slider kinematics), so it is printed on the sheet", changes_answer: true}
scene:
  title: "8.2 variant 17"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, l: m, alpha: deg, f: ""}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: rod, length: l}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # load 1 slides down the plane (direction 180° + α), left of the wheel
    - {kind: slides, body: "1", x: -0.5173, y: -0.4959, angle: "180 + alpha", coordinate: s1}
    - kind: thread
      name: "1-2"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
    - {kind: crank_slider, crank: "2", pin: R2, pin_angle: -54, slider: "4", rod: "3", length: l, x: 0, y: 0, angle: 0, side: 1}
  forces:
    - {kind: friction, body: "1", f: f}
