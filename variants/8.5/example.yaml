# Task 8.5, the worked example (Fig. 119, figure lost), rebuilt from the solution's text;
# tests/scenes/example85.yaml holds the same mechanism with the reasoning in comments.
# Book: k = 27.1 1/s, T = 0.23 s, y = 0.2 cos 27.1t + 0.3 sin 27.1t (cm) — all consistent
# (k = 27.09, T = 0.2320); its amplitude a = 3.6·10⁻² m is a slip: a = 0.357 cm = 3.6·10⁻³ m.
task: "8.5"
variant: "example"
title: "Load 1 on pulley 2, which carries the upright rod 6; the rod's tip drives rolling disk 4; spring at K"
picture: >-
  Load 1 hangs on a thread wound on block 2 (a solid disk, r2 = l/4). Rod 6 (length l) is fixed to
  block 2 and stands up from its axis; a light link from its upper end A drives the top B of
  disk 4, which rolls on a horizontal plane. A horizontal spring c is attached to the rod at K,
  3/4 l from the axis. The system is drawn at rest.
assumptions:
  - "As in the solution: r2 = l/4, K at 3/4 l from the axis, the spring horizontal; v_B = v_A (small vibrations)."
  - "r4 = 10 cm: the radius of the solid disk 4 cancels."
reasoning: >-
  The solution fixes the scene: v1 = ẏ, ω2 = ω6 = ẏ/r2 with r2 = l/4, v_C = v_B/2 = ẏ l/(2 r2) = 2ẏ,
  λ_K = 3y. T = (m1 + m2/2 + 16/3 m6 + 6 m4) ẏ²/2 = 24 ẏ²/2 (kg), Π = (9c − 8G6/l) y²/2 with
  c = 2000 N/m, so k = √(17607.6/24) = 27.09 1/s and T = 0.232 s; a = √(0.2² + (8/27.09)²) = 0.357 cm.
assumed:
  r4: {value: 10, unit: cm, why: "solid disk 4: its radius cancels", changes_answer: false}
cancels:
  r4: "a solid disk rolling: its radius cancels in T"
scene:
  title: "8.5 worked example (Fig. 119)"
  parameters: {m1: kg, m2: kg, m345: kg, m6: kg, l: m, r4: m, c: N/m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: l/4}
    - {name: "6", mass: m6, shape: rod, length: l}
    - {name: "4", mass: m345, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: l/4, y: -l, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: l/4, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 90, rigid: true}
    - {kind: rolls, body: "4", x: 1.5*l, y: l - r4, angle: 0, radius: r4}
    - kind: thread
      name: "7 (link A-B, massless)"
      segments: [{a: {body: "2", radius: l, side: left}, b: {body: "4", radius: r4, side: left}, angle: 0}]
  forces:
    - {kind: spring, name: K, body: "6", radius: l/4, at: 90, angle: 0, c: c}
