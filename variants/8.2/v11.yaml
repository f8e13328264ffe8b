# Task 8.2, variant 11: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "11"
title: "Load 1 slides down the α-plane; over pulley 2 it pulls roller 3 up the β-plane"
picture: >-
  A two-sided wedge with pulley 2 at its top. Load 1 lies on the left face, inclined at α = 30°, and
  slides down it. Its thread runs parallel to that face up to the fixed pulley 2, over the top of
  the pulley and down parallel to the right face (inclined at β = 45°) to the axle of roller 3,
  which rolls without slipping up the right face.
assumptions:
  - "Pulley 2 is a homogeneous disk (the table gives no radius of gyration for it); its radius cancels."
  - "Roller 3 (outer radius R3, radius of gyration i3) rolls without slipping on the β-plane; the thread is tied to its axle."
  - "Both thread branches are parallel to their planes and do not slip on pulley 2."
  - "Sliding friction acts on load 1 (f); rolling friction acts on roller 3 (δ), whose normal force is m3 g cos β."
reasoning: >-
  The row gives α and β, f and δ, R3 with i3 and no R2, so the scene is the classic double incline:
  load 1 slides (friction f) on the α-face, roller 3 rolls (resistance δ) on the β-face, and the
  unnumbered-radius pulley 2 at the apex is a uniform disk. Load 1 must go down: m1 (sin α − f cos α)
  = 0.3528 m beats m3 (sin β + δ/R3 cos β) = 0.1780 m, while the reverse (roller down) is impossible.
  All speeds equal v1 (roller: v3 = v1, ω3 = v1/R3), so A = m1 + m2/2 + m3 (1 + i3²/R3²) = 1.6736 m
  and the driving force is F = m g [m1 (sin α − f cos α) − m3 (sin β + (δ/R3) cos β)] = 0.17482 m g,
  constant. Then a1 = F/A = 1.0247 m/s² and v1 = √(2 a1 s) = 2.2635 m/s at s = 2.5 m. Every given
  enters: α, f through load 1's force, β, δ, R3 through the roller's force, i3 and R3 and all
  masses through A.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 11"
  parameters: {m1: kg, m2: kg, m3: kg, R2: m, R3: m, i3: m, alpha: deg, beta: deg, f: "", delta: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # load 1 on the left face: its line points down the face (180° + α)
    - {kind: slides, body: "1", x: -1.0883, y: -0.5129, angle: "180 + alpha", coordinate: s1}
    # roller 3 on the right face: line down the face (360° − β), the face on its right (below)
    - {kind: rolls, body: "3", x: 0.9357, y: -0.7943, angle: "360 - beta", radius: R3}
    - kind: thread
      name: "1-2-3"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3"}, angle: "360 - beta"}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
