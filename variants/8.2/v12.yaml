# Task 8.2, variant 12: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "12"
title: "Hanging load 4 pulls load 1 up the α-plane over pulley 3 and wheel 2"
picture: >-
  Load 1 lies on a rough plane inclined at α = 30°. Its thread runs up parallel to the plane to the
  small fixed pulley 3 at the top edge, over it, horizontally to the fixed wheel 2 (radius R2,
  radius of gyration i2), over the top of wheel 2 and down its right side to the hanging load 4.
  Load 4 descends and drags load 1 up the plane.
assumptions:
  - "Pulley 3 is a homogeneous disk (no radius of gyration given); its radius cancels."
  - "Wheel 2 turns about a fixed axis; the thread runs over its rim at R2 on both sides, without slipping."
  - "The thread is parallel to the plane at load 1, horizontal between the pulleys, vertical at load 4."
  - "Sliding friction acts on load 1 only (f); no rolling friction (variant 12 is not in that list)."
reasoning: >-
  The row gives one plane (α) with friction f on load 1, a wheel 2 with R2 and i2, a massive load
  4 = m and a light body 3 with no radius, so 3 is a small guide pulley (uniform disk) and 2 a
  wheel with a known radius of gyration. Load 1 cannot drag anything up by sliding down (its pull
  m (sin α − f cos α) = 0.327 m g is less than m4 g), and a movable block with load 4 cannot lift it
  either ((m3 + m4)/2 = 0.6 m < m1 (sin α + f cos α) = 0.673 m), so load 4 hangs directly and pulls
  load 1 up: F = g [m4 − m1 (sin α + f cos α)] = 0.32679 m g. All thread speeds equal v1, so
  A = m1 + m2 i2²/R2² + m3/2 + m4 = 2.3222 m (R3 cancels). a1 = F/A = 1.3805 m/s² and
  v1 = √(2 a1 s) = 2.6272 m/s at s = 2.5 m. α and f enter through load 1's force, R2 and i2 through
  wheel 2's inertia, every mass through A or F.
assumed:
  R3: {value: 6, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 12"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R3: m, alpha: deg, f: ""}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: fixed, body: "2", x: 0.8, y: "R3 - R2"}
    # load 1 moves UP the plane (direction α) toward pulley 3
    - {kind: slides, body: "1", x: -1.07, y: -0.55, angle: alpha, coordinate: s1}
    - {kind: slides, body: "4", x: "0.8 + R2", y: -1.0, angle: 270}
    - kind: thread
      name: "1-3-2-4"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: R3, side: left}, angle: alpha}
        - {a: {body: "3", radius: R3, side: left}, b: {body: "2", radius: R2, side: left}, angle: 0}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
