# Task 8.2, variant 29: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "29"
title: "Load 1 slides down the 30° face of a prism and pulls roller 3 up the 15° face over pulley 2"
picture: >-
  A fixed two-faced prism: its left face is inclined at α = 15°, its right face at β = 30°. Load 1
  lies on the right face; the light pulley 2 turns about a fixed axle at the apex. The thread,
  parallel to the right face, runs from load 1 up over pulley 2 and down, parallel to the left
  face, to the axle of the homogeneous roller 3 standing on the left face. Load 1 slides down and
  drags the roller up, rolling without slipping.
assumptions:
  - "Pulley 2 is a homogeneous disk (the table gives neither R2 nor i2); its radius cancels."
  - "Roller 3 is a homogeneous solid cylinder (no i3 in the table), rolls without slipping, and the thread is tied to its axle (v_C3 = v1)."
  - "Load 1 is on the steeper face β; on the 15° face it would only just overcome the roller (net 0.0025 m g), an answer no table value could be meant for."
reasoning: >-
  The row gives two angles, f and δ (load 1 slides on a rough plane, roller 3 rolls), R3 without
  i3 and no pulley data: a prism with load 1 on one face, roller 3 on the other and a uniform pulley
  2 at the apex. The light roller (m/8) cannot pull load 1 up, so load 1 slides down and drags the
  roller up; with load 1 on the β-face the driving force is g [m1 (sin β − f cos β) − m3 (sin α +
  δ cos α / R3)] = (0.326795 − 0.033042) m g = 0.293753 m g (R3 enters through δ/R3 = 0.005714).
  A = m1 + m2/2 + 3 m3/2 = 1 + 0.125 + 0.1875 = 1.3125 m (R2 cancels), constant, so a1 =
  0.293753·9.81/1.3125 = 2.196 m/s² and v1 = √(2 a1 s) = 3.246 m/s after s = 2.4 m. β and f enter
  the drive of load 1, α, δ and R3 the resistance of the roller, each mass A or the work.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 29"
  parameters: {m1: kg, m2: kg, m3: kg, R2: m, R3: m, alpha: deg, beta: deg, f: "", delta: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: 0.3976, y: -0.1141, angle: "-beta", coordinate: s1}
    - {kind: rolls, body: "3", x: -2.7305, y: -0.6281, angle: alpha, radius: R3}
    - kind: thread
      name: "3-2-1"
      segments:
        - {a: {body: "3"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "1"}, angle: "-beta"}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
