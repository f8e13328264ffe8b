# Task 8.2, variant 2: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "2"
title: "Load 1 slides down the α-plane; the thread over pulley 2 pulls roller 3 up the β-plane"
picture: >-
  A ridge with two faces: on the left a plane inclined at α = 30°, on the right a plane inclined
  at β = 45°; the fixed pulley 2 sits at the top. Load 1 lies on the α-plane and slides down it.
  Its thread runs parallel to the α-plane up to pulley 2, over it, and down parallel to the
  β-plane to the axle of roller 3, which rolls without slipping up the β-plane.
assumptions:
  - "Pulley 2 is a homogeneous disk (the table gives no radius of gyration for it); its radius cancels."
  - "Roller 3 (outer radius R3, radius of gyration i3) is pulled by its axle and rolls without slipping on the β-plane."
  - "Sliding friction acts on load 1 (f), rolling friction on roller 3 (δ), with the normal forces m1 g cos α and m3 g cos β (the strings are parallel to the planes)."
  - "The thread does not slip on pulley 2."
reasoning: >-
  The row gives α and β (two planes), R3 with i3 (a roller that is not a uniform disk), f (load 1
  slides) and δ (body 3 rolls), and no R2 or i2, so pulley 2 is a uniform disk whose radius
  cancels: load 1 on the α-plane drives roller 3 up the β-plane over pulley 2. All points move with
  v1 (roller centre v1, ω3 = v1/R3, ω2 = v1/R2), so A = m1 + m2/2 + m3 (1 + i3²/R3²) = 1.7315 m, and the
  work is constant per metre: F = m g [m1 (sin α − f cos α) − m3 (sin β + δ cos β / R3)] / m =
  (0.30947 − 0.23570 − 0.00157) m g = 0.07220 m g > 0, so the system starts moving the way the statement
  says (roller 3 alone cannot pull load 1 up: m3 sin β < m1 sin α). Then a1 = F/A = 0.4091 m/s² and
  v1 = sqrt(2 a1 s) = 1.279 m/s after s = 2 m. Every given enters: α and f in the drive, β, δ and R3
  in the resistance of roller 3, i3 and R3 in its kinetic energy, each mass in A or in the work.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 2"
  parameters: {m1: kg, m2: kg, m3: kg, alpha: deg, beta: deg, f: "", delta: m, R2: m, R3: m, i3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R3}
  connections:
    - {kind: slides, body: "1", x: -0.8982, y: -0.4031, angle: "180 + alpha", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    # roller 3 on the β-plane (descending to the right); it moves up-left, i.e. backwards along
    # the line direction -β, whose right-hand side is the plane
    - {kind: rolls, body: "3", x: 2.2707, y: -2.1293, angle: "-beta", radius: R3}
    - kind: thread
      name: "1-2-3"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3"}, angle: "-beta"}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
