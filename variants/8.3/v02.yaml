# Task 8.3, variant 2: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O1 of the rocker at (0, 0).
task: "8.3"
variant: "2"
title: "Rocker O1B with a slot, driven by a slider A whose pin slides in the slot"
picture: >-
  The rocker (a slotted lever) turns about the fixed axis O1. The slider A moves in a horizontal
  guide; a pin on it slides along the rocker's slot, at the distance O1A from O1. The force P on
  the slider acts along the guide to the right; a couple of moment M (counter-clockwise) on the
  rocker holds the mechanism.
configuration:
  - "the rocker is inclined at φ = 30° to the horizontal guide of the slider A (up to the right)"
  - "the guide of A is horizontal, O1A sin φ = 10 cm above O1; the rocker is drawn 30 cm long"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 2): the weights do no work."
  - "The pin of the slider slides in the slot without friction (the statement neglects resistance)."
  - "The angle φ = 30° and the rocker's length are not given (the figure is lost); the length does not change M."
reasoning: >-
  The row gives O1A and P and asks for M: a couple on a rocker balancing a force on a slider,
  through a slot. A stays on the horizontal line y = O1A sin φ and on the rocker: x_A = y cot φ,
  so δx_A = −(O1A sin φ / sin² φ) δφ = −(O1A / sin φ) δφ. Then M δφ + P δx_A = 0 gives
  M = P O1A / sin φ = 100·0.2/0.5 = 40 N·m.
hand: "P*O1A/sin(phi*pi/180)"
assumed:
  phi: {value: 30, unit: deg, why: "the drawn inclination of the rocker (the figure is lost)", changes_answer: true}
  L: {value: 30, unit: cm, why: "the rocker's drawn length; it does not change M", changes_answer: false}
scene:
  title: "8.3 variant 2"
  parameters: {O1A: m, phi: deg, L: m, P: N, M: N*m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O1", mass: 0, shape: disk, radius: L/20}
    - {name: "2", mass: 0, shape: rod, length: L}
    - {name: "A", mass: 0}
  connections:
    - {kind: fixed, body: "O1", x: 0, y: 0}
    - {kind: carried, body: "2", carrier: "O1", radius: L/2, angle: phi, rigid: true}
    # The slot: A's pin stays on the rocker's line, fixed in the rocker (its travel along it is free).
    - {kind: slides, body: "A", carrier: "2", x: O1A*cos(phi*pi/180), y: O1A*sin(phi*pi/180), angle: phi, rotates: true}
    # q: the travel of the slider A along its guide (m, to the right).
    - {kind: slides, body: "A", x: O1A*cos(phi*pi/180), y: O1A*sin(phi*pi/180), angle: 0, coordinate: q}
  forces:
    - {kind: couple, body: "O1", moment: M}
    - {kind: force, body: "A", magnitude: P, angle: 0}
