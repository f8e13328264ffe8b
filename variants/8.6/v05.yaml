# Task 8.6, variant 5: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "5"
title: "Plate 3 on a smooth table with block 4 on it (rough contact); each is pulled by a hanging load over its own pulley of the common axle"
picture: >-
  Plate 3 lies on a smooth horizontal table; block 4 lies on the plate, the contact between them
  being rough (coefficient f). At the right edge of the table pulleys 5 and 6 turn freely (and
  independently) on a common fixed horizontal axle. A horizontal thread from plate 3 runs over
  pulley 5 (radius r) down to load 1; a horizontal thread from block 4 runs over pulley 6
  (radius 2r, in front of pulley 5) down to load 2. x1 and x2 are the descents of loads 1 and 2.
  The system starts from rest; block 4 slides to the right over the plate.
assumptions:
  - "Pulleys 5 and 6 are solid homogeneous disks of equal masses m6 = m5 (the row's note); their radii (r and 2r, chosen so that the threads run at the heights of the plate and of the block) cancel from the answers: J/R² = m/2 for a disk."
  - "The table is smooth under plate 3; sliding friction f acts only between block 4 and plate 3 (N = m4 g: the block's thread is horizontal)."
  - "The threads are horizontal between the bodies and the pulleys and vertical below them; they do not slip on the pulleys. Loads 1, 2, plate 3 and block 4 translate."
  - "The equations are written for block 4 sliding to the right relative to the plate, the sense in which it starts from rest (it is pulled harder: 2mg on 2m + 2m + m versus mg on m + 4m + m)."
reasoning: >-
  The row gives five masses, f, the absolute coordinates x1, x2 of two loads and the note that
  pulleys 5 and 6 turn freely on one axle (m6 = m5): two thread systems over the two pulleys,
  coupled only by friction between the bodies they pull; the simplest is block 4 lying on plate
  3. Kinematics: v3 = ẋ1, ω5 = ẋ1/r; v4 = ẋ2, ω6 = ẋ2/(2r). T = ½[(m1 + m3 + m5/2) ẋ1² +
  (m2 + m4 + m5/2) ẋ2²] = ½[6 m ẋ1² + 5 m ẋ2²]. Friction on block 4 is −f m4 g (against its
  sliding relative to the plate, ẋ2 − ẋ1 > 0), on the plate +f m4 g: Q1 = m1 g + 2 f m g,
  Q2 = m2 g − 2 f m g. Equations: 6 m ẍ1 = m g (1 + 2f); 5 m ẍ2 = 2 m g (1 − f). From rest
  without friction ẍ1 = g/6 < ẍ2 = 2g/5, so the block slides forward; with f = 0.1 ẍ2 − ẍ1 =
  0.36 g − 0.2 g > 0: it keeps sliding. Uniform accelerations: x1 = g (1 + 2f) t²/12,
  x2 = g (1 − f) t²/5.
check_values: {m: 1.0, r: 0.1, f: 0.1}
law_horizon: 1.0
scene:
  title: "8.6 variant 5"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, r: m, f: ""}
  coordinates: [x1, x2]
  vertical: true
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3}
    - {name: "4", mass: m4}
    - {name: "5", mass: m5, shape: disk, radius: r}
    - {name: "6", mass: m5, shape: disk, radius: 2*r}
  connections:
    - {kind: fixed, body: "5", x: 0, y: 0}
    - {kind: fixed, body: "6", x: 0, y: 0}
    - {kind: slides, body: "1", x: r, y: -5*r, angle: 270, coordinate: x1}
    - {kind: slides, body: "2", x: 2*r, y: -7*r, angle: 270, coordinate: x2}
    - {kind: slides, body: "3", x: -8*r, y: r, angle: 0}
    - {kind: slides, body: "4", carrier: "3", x: -6*r, y: 2*r, angle: 0}
    - kind: thread
      name: "3-1"
      segments:
        - {a: {body: "3"}, b: {body: "5", radius: r, side: left}, angle: 0}
        - {a: {body: "5", radius: r, side: left}, b: {body: "1"}, angle: 270}
    - kind: thread
      name: "4-2"
      segments:
        - {a: {body: "4"}, b: {body: "6", radius: 2*r, side: left}, angle: 0}
        - {a: {body: "6", radius: 2*r, side: left}, b: {body: "2"}, angle: 270}
  forces:
    - {kind: friction, body: "4", f: f}
