# Task 8.2, variant 23: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "23"
title: "Hanging load 4 pulls load 1 up a 30° plane over pulley 2 (radius of gyration i2) and pulley 3"
picture: >-
  Load 1 lies on a plane inclined at α = 30°. Its thread runs parallel to the plane up to pulley 2
  (radius R2, radius of gyration i2) at the top of the plane, over it horizontally to the light
  pulley 3, over that and down to load 4, which hangs freely. Both pulleys turn about fixed axles.
  Load 4 descends and drags load 1 up the plane.
assumptions:
  - "Pulley 3 is a homogeneous disk (the table gives neither R3 nor i3); its radius cancels."
  - "The thread is wound on pulley 2 at its outer radius R2 and does not slip on either pulley."
  - "Friction acts on load 1 only (f = 0.10); no rolling friction (variant 23 is not in that list)."
reasoning: >-
  The row gives one angle, f, R2 with i2 and four masses, with sliding friction on load 1 and no
  rolling body: load 1 on the α-plane, a fixed pulley 2 with a radius of gyration, a light pulley 3
  (m/10, a uniform disk) and a hanging load 4. Load 1 alone cannot lift load 4 (m g (sin 30° −
  0.1 cos 30°) = 0.41 m g < 0.8 m g), nor 4 hung from a movable block ((m3 + m4)/2 = 0.45 m), so
  load 4 descends and drags load 1 up the plane: driving force g [m4 − m1 (sin α + f cos α)] =
  0.21340 m g. A = m1 + m2 i2²/R2² + m3/2 + m4 = 1 + 0.81 + 0.05 + 0.8 = 2.66 m (R3 cancels), so
  a1 = 0.21340·9.81/2.66 = 0.7870 m/s² and v1 = √(2 a1 s) = 1.255 m/s after s = 1 m. α and f
  enter the resistance of load 1, R2 and i2 the inertia of pulley 2, every mass A or the work.
assumed:
  R3: {value: 8, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 23"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R3: m, alpha: deg, f: ""}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "1", x: -1.49, y: -0.63, angle: alpha, coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "3", x: 1.0, y: 0.12}
    - {kind: slides, body: "4", x: 1.08, y: -1.2, angle: 270}
    - kind: thread
      name: "1-2-3-4"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3", radius: R3, side: left}, angle: 0}
        - {a: {body: "3", radius: R3, side: left}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
