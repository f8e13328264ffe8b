# Task 8.6, variant 7: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "7"
title: "Load 1 on a smooth table; its thread over block 3 is wound on wheel 4, which unwinds carrying load 2 on its axle"
picture: >-
  Load 1 lies on a smooth horizontal table; the force P1 pulls it horizontally to the left, away
  from the table's edge. A horizontal thread tied to load 1 runs to the right, over block 3 (axle
  fixed at the edge of the table), and down; its lower end is wound on wheel 4, which hangs on it
  and unwinds (the thread leaves the right side of wheel 4, straight below the right side of
  block 3). Load 2 hangs from the axle of wheel 4 in a stirrup and is pulled down by the vertical
  force P2. x1 is the travel of load 1 to the right (towards block 3), x2 the descent of load 2
  (and of the axle of wheel 4).
assumptions:
  - "Block 3 and wheel 4 are solid homogeneous disks of radius r (no i given); the thread does not slip on them."
  - "The table is smooth (the row gives no f); load 1 and load 2 translate; load 2 hangs rigidly from the axle of wheel 4 (the stirrup is massless)."
  - "P1 is horizontal (to the left, on load 1), P2 vertical (downwards, on load 2)."
reasoning: >-
  Four masses, two constant forces P1, P2 and two absolute coordinates x1, x2 of loads 1 and 2
  (3m each): bodies 3 and 4 (m each) are then a block and a wheel. One thread with a fixed block
  3 and a wheel 4 unwinding from it (a Maxwell wheel) gives two degrees of freedom: the descent
  of wheel 4 is not tied to the travel of load 1. Kinematics: v1 = ẋ1, ω3 = ẋ1/r; the thread
  runs down at ẋ1, the axle of wheel 4 at ẋ2, so ω4 = (ẋ2 − ẋ1)/r; v2 = ẋ2. T = ½[(m1 + m3/2 +
  m4/2) ẋ1² − m4 ẋ1ẋ2 + (m2 + 3 m4/2) ẋ2²] = ½[4 m ẋ1² − m ẋ1ẋ2 + 4.5 m ẋ2²]. Q1 = −P1,
  Q2 = (m2 + m4) g + P2 = 4 m g + P2. Equations: 4 m ẍ1 − m ẍ2/2 = −P1;
  −m ẍ1/2 + 4.5 m ẍ2 = 4 m g + P2. Linear with constant coefficients: uniform accelerations
  from rest, ẍ1 = (−18 P1 + 2 P2 + 8 m g)/(71 m), ẍ2 = (−2 P1 + 16 P2 + 64 m g)/(71 m). With
  P1 = 5 N, P2 = 20 N, m = 1 kg: ẍ1 = 0.40 m/s² (load 1 is drawn towards the block) and
  ẍ2 = 13.2 m/s² (faster than g: P2 helps); the thread stays taut (its tension at load 1 is
  P1 + m1 ẍ1 > 0).
check_values: {m: 1.0, r: 0.1, P1: 5.0, P2: 20.0}
law_horizon: 1.0
scene:
  title: "8.6 variant 7"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, P1: N, P2: N}
  coordinates: [x1, x2]
  vertical: true
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4, shape: disk, radius: r}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: slides, body: "1", x: -7*r, y: r, angle: 0, coordinate: x1}
    - {kind: slides, body: "2", x: 0, y: -10*r, angle: 270, coordinate: x2}
    - {kind: slides, body: "4", x: 0, y: -6*r, angle: 270, rotates: true}
    - {kind: attached, body: "4", to: "2", along: 270}
    - kind: thread
      name: "1-3-4"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: r, side: left}, angle: 0}
        - {a: {body: "3", radius: r, side: left}, b: {body: "4", radius: r, side: left}, angle: 270}
  forces:
    - {kind: force, body: "1", magnitude: P1, angle: 180}
    - {kind: force, body: "2", magnitude: P2, angle: 270}
