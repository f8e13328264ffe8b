# Task 8.6, variant 1: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "1"
title: "Prism 2 on a smooth floor; load 1 on its 45° face pulls load 4 up its vertical side over block 3"
picture: >-
  Prism 2 stands on a smooth horizontal floor and can slide along it (x, to the right). Its left
  face is inclined at α = 45° and rises to the right; at the top corner block 3 turns about an
  axle fixed in the prism. Load 1 lies on the smooth inclined face; a thread from it runs up
  parallel to the face, over block 3 and down to load 4, which hangs along the prism's vertical
  right side in a smooth vertical guide of the prism. ξ is the travel of load 1 down the face
  relative to the prism.
assumptions:
  - "The inclined face of prism 2 makes α = 45° with the horizontal; all contacts are smooth (the row gives no f)."
  - "Block 3 is a solid homogeneous disk of radius r (no i3y given) on an axle fixed in prism 2; the thread does not slip on it."
  - "Load 4 moves in a smooth vertical guide on the right side of prism 2 (so its thread stays vertical while the prism moves)."
  - "Loads 1 and 4 are translating bodies (particles); the prism translates."
reasoning: >-
  The row has four masses, no forces, no friction and the coordinates x, ξ: a body moving on a
  body that slides on a smooth floor, the system moving under gravity alone from rest. The
  simplest mechanism that uses all four masses: prism 2 (6m) with load 1 (2m) on its inclined
  face, tied by a thread over block 3 (m, on the prism) to load 4 (m) hanging by the prism. With
  ξ the relative travel of load 1 down the face: v1² = ẋ² − 2ẋξ̇ cos45° + ξ̇², ω3 = ξ̇/r, load 4
  rises relative to the prism at ξ̇: v4² = ẋ² + ξ̇². T = ½[10 m ẋ² − 2√2 m ẋξ̇ + 3.5 m ξ̇²]
  (block 3: m ẋ²/2 + (m r²/2)(ξ̇/r)²/2). Q_x = 0 (all forces vertical or internal), Q_ξ =
  m1 g sin45° − m4 g = (√2 − 1) m g. Equations: 10 m ẍ − √2 m ξ̈ = 0;
  −√2 m ẍ + 3.5 m ξ̈ = (√2 − 1) m g. Linear with constant coefficients: uniform accelerations
  from rest, ξ̈ = 10(√2 − 1)g/33 = 0.1255 g, ẍ = √2 ξ̈/10. Load 1 slides down (2m g sin45° =
  1.41 mg > mg) and the prism moves right.
check_values: {m: 1.0, r: 0.1}
law_horizon: 1.0
assumed:
  alpha: {value: 45, unit: deg, why: "inclination of the face of prism 2 (not given by the table)", changes_answer: true}
scene:
  title: "8.6 variant 1"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, alpha: deg}
  coordinates: [x, xi]
  vertical: true
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    # block 3 at the top corner of the prism, 3r right and 3r up from the prism's reference point
    - {kind: carried, body: "3", carrier: "2", radius: "3*sqrt(2)*r", angle: 45}
    # load 1 on the face: 4r down the face from the thread's tangent point on block 3
    - {kind: slides, body: "1", carrier: "2", angle: "180 + alpha", coordinate: xi,
       x: "3*r - sqrt(2)*r/2 - 2*sqrt(2)*r", y: "3*r + sqrt(2)*r/2 - 2*sqrt(2)*r"}
    - {kind: slides, body: "4", carrier: "2", angle: 270, x: 4*r, y: 0}
    - kind: thread
      name: "1-4"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: r, side: left}, angle: alpha}
        - {a: {body: "3", radius: r, side: left}, b: {body: "4"}, angle: 270}
