# Task 8.2, variant 27: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "27"
title: "Roller 3 rolls down a 30° plane and lifts hanging load 1 over pulleys 2 and 4"
picture: >-
  A homogeneous roller 3 stands on a plane inclined at α = 30° that descends to the right. Its
  axle is tied to a thread that runs parallel to the plane up to pulley 2 (radius R2, radius of
  gyration i2) at the top of the plane, over it, horizontally to the left to pulley 4 (a light
  homogeneous disk), over that and down to load 1, which hangs freely. Both pulleys turn about
  fixed axles. The roller rolls down without slipping and lifts load 1.
assumptions:
  - "Roller 3 is a homogeneous solid cylinder (no i3 in the table), rolls without slipping, and the thread is tied to its axle (v_C3 = v1)."
  - "Pulley 4 is a homogeneous disk (the table gives only its mass); its radius cancels."
  - "Load 1 hangs vertically and has no friction (variant 27 is not in the sliding-friction list); rolling friction δ acts on roller 3."
reasoning: >-
  The row gives one angle, δ (roller 3 must roll), no f (load 1 is not on a rough plane), R2 with
  i2, R3 and four masses: roller 3 on the α-plane, pulley 2 with a radius of gyration at its top, a
  light pulley 4 and a hanging load 1 fit all of them. Load 1 (m) cannot drag the roller up
  (6 m g sin 30° = 3 m g), so the roller rolls down and lifts load 1: driving force g [m3 (sin α −
  δ cos α / R3) − m1] = 1.94804 m g (R3 enters only through δ/R3 = 0.01). A = m1 + m2 i2²/R2² +
  m4/2 + 3 m3/2 = 1 + 0.64 + 0.25 + 9 = 10.89 m, constant, so a1 = 1.94804·9.81/10.89 = 1.755 m/s²
  and v1 = √(2 a1 s) = 2.649 m/s after s = 2 m. α and δ enter the drive, R2 and i2 pulley 2's
  inertia, every mass A or the work.
assumed:
  R4: {value: 10, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 27"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R3: m, R4: m, alpha: deg, delta: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4, shape: disk, radius: R4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "4", x: -1.0, y: 0.1}
    - {kind: rolls, body: "3", x: 0.79, y: -0.23, angle: "-alpha", radius: R3}
    - {kind: slides, body: "1", x: -1.1, y: -1.5, angle: 90, coordinate: s1}
    - kind: thread
      name: "3-2-4-1"
      segments:
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3"}, angle: "-alpha"}
        - {a: {body: "4", radius: R4, side: left}, b: {body: "2", radius: R2, side: left}, angle: 0}
        - {a: {body: "1"}, b: {body: "4", radius: R4, side: left}, angle: 90}
  forces:
    - {kind: rolling_friction, body: "3", delta: delta}
