# Task 8.5, variant 1: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "1"
title: "Block 2 with a horizontal rod 6 welded to it; a vertical spring holds the middle of the rod"
picture: >-
  Load 1 hangs on a vertical thread wound on the right of block 2 (a solid disk on a fixed
  horizontal axis). Rod 6 is welded to block 2 at one end, on its axis, and points horizontally to
  the right, in front of the load's thread. A vertical spring hangs from the ceiling and holds the middle
  K of the rod (l/2 from the axis). At rest the spring is stretched and pulls K up, balancing the
  moments of the load's and the rod's weights.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/4, as in the worked example (Fig. 119); r2 does not cancel (it is the lever of the load against the rod)."
  - "Rod 6 is thin and homogeneous, welded to block 2 with its end on the axis, horizontal at rest."
  - "The spring stays vertical (small vibrations); the thread is weightless and does not slip."
reasoning: >-
  The row gives l, m1, m2, m6 and c only, so the mechanism is the worked example's block 2 with a
  welded rod 6 and without disk 4; the rod is drawn horizontal, the spring at its middle. With
  φ = y/r2 = 4y/l: T1 = m1 ẏ²/2, T2 = (m2 r2²/2) φ̇²/2, T6 = (m6 l²/3) φ̇²/2, so A = m1 + m2/2 +
  16 m6/3 = 1 + 1 + 16 = 18 kg. K moves vertically by λ = (l/2) sin φ ≈ 2y, so C = 4c = 16000 N/m;
  the horizontal rod's centre moves to first order only, so its weight adds nothing to C, and the
  static equation c f_st l/2 = G1 r2 + G6 l/2 (f_st = 8.58 mm) removes G1 and G6 from Π. Then
  k = sqrt(16000/18) = 29.81 1/s, T = 2π/k = 0.2107 s. Every given enters: m1, m2, m6 and l
  through A (l/r2 = 4 and the rod's moment of inertia), c through C; y0 and ẏ0 fix the amplitude
  a = sqrt(y0² + (ẏ0/k)²).
assumed:
  r2: {value: 12.5, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
scene:
  title: "8.5 variant 1"
  parameters: {m1: kg, m2: kg, m6: kg, l: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.4, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 0, rigid: true}
  forces:
    # K is the rod's centre; the anchor on the ceiling is above it: e points down (anchor to K).
    - {kind: spring, name: K, body: "6", angle: 270, c: c}
