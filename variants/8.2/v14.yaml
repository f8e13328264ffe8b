# Task 8.2, variant 14: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "14"
title: "Hanging load 1 pulls, over pulley 2, cart 4 on two equal wheels 3 along a horizontal track"
picture: >-
  Cart 4 (platform) stands on a horizontal track on two equal wheels 3 (radius R3), one on each
  axle, which roll without slipping. A horizontal thread tied to the cart runs to the fixed pulley
  2 at the end of the track, over it and down to load 1, which hangs and descends.
assumptions:
  - "The two wheels 3 are homogeneous disks of radius R3, each of mass m3 (the note: the masses of all the wheels are equal); the cart is drawn side-on, so two wheels are seen."
  - "The wheel axles turn in the cart without friction; m4 is the cart's mass without the wheels."
  - "Rolling friction acts at both wheels' contacts with the track; the normal forces add up to (2 m3 + m4) g whatever their split (the thread is horizontal)."
  - "Pulley 2 is a homogeneous disk; its radius cancels. No sliding friction (variant 14 is not in that list: load 1 hangs)."
reasoning: >-
  Variant 14 gives no angle and no f, so everything is on horizontal and vertical lines and load 1
  hangs; rolling friction of body 3 and the note on the wheels point to a cart 4 running on wheels
  3, pulled by load 1 over pulley 2 (uniform disk, R2 not given). The note only makes sense if m3 is
  the mass of one wheel, so the cart has two wheels of m3 = 5m each (side view). Speeds: cart and
  wheel centres v1, ω3 = v1/R3, pulley ω2 = v1/R2, so A = m1 + m2/2 + m4 + 2 (3/2) m3 = 20.25 m;
  F = g [m1 − (δ/R3)(2 m3 + m4)] = 0.888 m g. a1 = F/A = 0.43019 m/s², v1 = √(2 a1 s) = 1.3118 m/s
  at s = 2 m. R3 and δ enter through the rolling resistance, every mass through A (m1, m3, m4 also
  through F).
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 14"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, R3: m, delta: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    # both wheels 3 together (same centre speed and angular speed): mass 2 m3
    - {name: "3", mass: "2*m3", shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "4", x: -1.2, y: "R2", angle: 0}
    - {kind: rolls, body: "3", x: -1.2, y: "R2 - 0.15", angle: 0, radius: R3}
    - {kind: slides, body: "1", x: "R2", y: -0.8, angle: 270, coordinate: s1}
    - {kind: attached, body: "3", to: "4", along: 0}   # the wheel axles are fixed in the cart
    - kind: thread
      name: "4-2-1"
      segments:
        - {a: {body: "4"}, b: {body: "2", radius: R2, side: left}, angle: 0}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "1"}, angle: 270}
  forces:
    - {kind: rolling_friction, body: "3", delta: delta, normal: "(2*m3 + m4)*g"}
