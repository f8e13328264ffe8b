# Task 8.2, variant 20: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "20"
title: "Load 1 slides down the α-plane, turns wheel 2, whose crank AB and slider B push roller 3 to and fro"
picture: >-
  Load 1 slides down a rough plane inclined at α = 30° (left of wheel 2). Its thread runs up
  parallel to the plane and is wound on the rim of wheel 2 (radius R2, radius of gyration i2, fixed
  axis O). A pin A on the rim of wheel 2, initially at the top, drives the massless link AB; the
  massless slider B moves in a horizontal guide through O (right of the wheel) and, through the
  massless horizontal link BC, drags the centre C of roller 3 (a homogeneous cylinder of radius
  R3), which rolls without slipping on the horizontal floor. When load 1 has moved s, wheel 2 has
  turned by s/R2 = π: A is at the bottom, and B and roller 3 are back where they started.
assumptions:
  - "The crank pin A sits on the rim of wheel 2 (OA = R2); the guide of B is the horizontal line through O; link BC is horizontal."
  - "The length of link AB, l = 4 R2 = 80 cm (as l = 4 R3 in the worked example), is not in the table; it changes the answers (it sets the roller's path), so it is printed on the sheet."
  - "Roller 3 is a homogeneous cylinder (no radius of gyration given); rolling friction acts on it with normal force m3 g (BC horizontal)."
  - "Sliding friction acts on load 1 (f); the guide of B is smooth."
reasoning: >-
  The note (massless slider B, links AB and BC) and the row (wheel 2 with R2, i2; a heavy body 3 =
  20m with R3 and δ) give the worked example's crank-slider: load 1 sliding with friction on the
  α-plane turns wheel 2, and roller 3 (rolling friction) is dragged by B. s = 0.2π m turns the
  wheel by exactly π from A at the top to A at the bottom, where AB translates: v_B = v_C3 = v1,
  ω3 = v1/R3, so A(s) = m1 + m2 i2²/R2² + (3/2) m3 = 32.28 m (also A(0)). The roller goes left by
  B0B' = R2 + √(l² − R2²) − l = 0.17460 m and back, so W = m1 g s (sin α − f cos α) − (δ/R3) m3 g
  · 2 B0B' = (0.25975 − 0.09312) m g·m = 0.16663 m g·m and v1 = √(2W/A) = 0.31824 m/s. At the end
  A' = 3 m3/√(l² − R2²) = 77.460 m per m and the resistance is (δ/R3) m3 g, so a1 = [m1 g (sin α −
  f cos α) − (δ/R3) m3 g − A' v1²/2]/A = −0.0769 m/s² (decelerating, as in the worked example; the
  mean v1²/(2s) = 0.0806 m/s²). α, f through load 1, R2, i2 through wheel 2, R3, δ, m3 through the
  roller.
assumed:
  l: {value: "4*R2", unit: "", why: "length of link AB = 4 R2 = 80 cm (as in the worked example): not given; it does not cancel (the roller's path and A'), so it is printed on the sheet", changes_answer: true}
  L3: {value: 40, unit: cm, why: "length of the massless link BC: a drawing choice, it cancels", changes_answer: false}
scene:
  title: "8.2 variant 20"
  parameters: {m1: kg, m2: kg, m3: kg, R2: m, i2: m, R3: m, l: m, L3: m, alpha: deg, f: "", delta: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: B, mass: 0}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # load 1 slides down the plane (direction 180° + α), left of the wheel
    - {kind: slides, body: "1", x: -1.0449, y: -0.3723, angle: "180 + alpha", coordinate: s1}
    - kind: thread
      name: "1-2"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
    - {kind: crank_slider, crank: "2", pin: R2, pin_angle: 90, slider: B, length: l, x: 0, y: 0, angle: 0, side: 1}
    # roller 3 on the floor, its centre on the guide's level (BC horizontal)
    - {kind: rolls, body: "3", x: "sqrt(l^2 - R2^2) + L3", y: 0, angle: 0, radius: R3}
    - kind: thread
      name: "B-3 (link BC)"
      segments:
        - {a: {body: B}, b: {body: "3"}, angle: 0}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
