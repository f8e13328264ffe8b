# Task 8.2, variant 1: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "1"
title: "Load 1 slides down a 60° plane; the thread over pulley 2 lifts movable block 3 with load 4"
picture: >-
  Load 1 lies on a plane inclined at β = 60° and slides down it. Its thread runs parallel to the
  plane up to the fixed pulley 2, over it and down to the movable block 3; it passes under block 3
  and is tied to the ceiling. Load 4 hangs from the axle of block 3.
assumptions:
  - "Pulley 2 and block 3 are homogeneous disks (the table gives no radii of gyration); their radii cancel."
  - "Both branches of the thread at block 3 are vertical; the thread does not slip on the pulleys."
  - "Friction acts on load 1 only (f = 0.10); no rolling friction (variant 1 is not in that list)."
reasoning: >-
  Only β, f, s and four masses are given, with friction on body 1 and no rolling friction, so the
  simplest scene that uses every given is load 1 on the β-plane driving a fixed pulley and a
  movable block that lifts load 4. The masses fit it: the driving force m g (sin 60° − 0.1 cos 60°)
  = 0.816 m g beats the resistance (m3 + m4) g / 2 = 0.767 m g only just, so the system starts
  moving (a1 = 0.142 m/s²) the way the statement says. A = m1 + m2/2 + 3 m3/8 + m4/4 = 3.408 m
  (disk radii cancel); v1 = 0.754 m/s after s = 2 m. Every given enters: β and f through the
  driving force, each mass through A or the work.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
  R3: {value: 8, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 1"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, beta: deg, f: "", R2: m, R3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    # Load 1 sits on the line of its thread, 1.4 m below the tangent point of pulley 2.
    - {kind: slides, body: "1", x: -0.7866, y: -1.1624, angle: "180 + beta", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "3", x: "R2 + R3", y: -1.0, angle: 90, rotates: true}
    - {kind: slides, body: "4", x: "R2 + R3", y: -1.5, angle: 90}
    - kind: thread
      name: "1-2-3-ceiling"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: beta}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
    - kind: thread
      name: "3-4"
      segments:
        - {a: {body: "3"}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
