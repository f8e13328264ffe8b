# Task 8.2, variant 16: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "16"
title: "Load 1 on movable block 4 turns sun wheel 2 of a planetary gear; planet 3 rolls inside a fixed ring"
picture: >-
  A planetary gear stands in a vertical plane. Sun wheel 2 (a homogeneous disk of radius R2) turns
  about the fixed horizontal axle O. A thread wound on wheel 2 at R2 (on its front face, clear of the ring gear) leaves it on the left, runs down,
  passes under the movable block 4 and is tied to the ceiling; load 1 hangs from the axle of block
  4. Planet 3 (a homogeneous disk of radius R3) meshes with sun 2 and with the fixed internal ring
  gear of radius R2 + 2 R3 = 34 cm; its axle is carried by the massless cage O C3 of length R2 + R3
  = 22 cm, which turns freely about O. In the initial state the cage hangs straight down (planet 3
  at its lowest point). When load 1 has moved s = 0.05π m, wheel 2 has turned by 2 s/R2 = π and
  the cage by s/(R2 + R3) = 5π/22 = 40.9°.
assumptions:
  - "Wheel 2, planet 3 and block 4 are homogeneous disks (no radius of gyration given); the radius of block 4 is not given and cancels. The thread is wound on wheel 2 at the radius R2 and does not slip on wheel 2 or block 4; both branches at block 4 are vertical."
  - "The fixed ring gear is internal with radius R2 + 2 R3 = 34 cm (fixed by the geometry of the mesh, not an extra datum; a fixed sun inside wheel 2 is impossible, 2 R3 > R2); the cage is massless (the row's note)."
  - "The gear stands in the vertical plane of the figure, so the weight of planet 3 works as the cage turns; in the initial state the cage hangs vertically down (planet 3 at rest in its lowest position)."
  - "No sliding or rolling friction (variant 16 is in neither list); the gears mesh without loss."
reasoning: >-
  No angles and no f: load 1 hangs. The row gives wheel 2 and planet 3 with radii only (homogeneous
  disks), a fourth body of mass m4 = m/10 with no dimension, and the note "neglect the mass of the
  cage": a planetary gear whose sun 2 is driven by a thread and whose planet 3 rolls in a fixed
  ring (R3 > R2/2 rules out a fixed sun inside wheel 2). Body 4 is taken as the movable block that
  carries load 1, as in variant 4: it needs no datum besides its mass (a disk's radius cancels).
  With it s = 0.05π m turns wheel 2 by exactly 2 s/R2 = π, the worked example's angle; the cage
  turns by s/(R2 + R3) = 5π/22 = 40.9° (not a round angle; no reading of the row makes both round).
  Kinematics: v4 = v1, ω4 = v1/R4, the thread leaves wheel 2 at 2 v1, ω2 = 2 v1/R2; the planet's
  contact with the fixed ring is its instantaneous centre, so v_C3 = ω2 R2/2 = v1, ω3 = v1/R3,
  ωc = v1/(R2 + R3). T = A v1²/2 with A = m1 + (3/2) m4 + (m2 R2²/2)(2/R2)² + (3/2) m3 = 1 + 0.15 +
  0.2 + 0.075 = 1.425 m, constant. Work: (m1 + m4) g s = 1.1·0.15708 g = 0.172788 m g·m; the planet
  rises by (R2 + R3)(1 − cos 40.909°) = 0.22·0.24425 = 0.053735 m, work −m3 g·0.053735 = −0.0026868
  m g·m; W = 0.170101 m g·m = 1.66869 J per kg, v1 = √(2W/A) = √2.34202 = 1.530 m/s. Equation of
  motion: A a1 = (m1 + m4) g − m3 g sin φc (R2 + R3) dφc/ds = g (1.1 − 0.05 sin 40.909°) = g·1.067257
  = 10.4698 N per kg, a1 = 10.4698/1.425 = 7.347 m/s² at the end (7.573 m/s² at rest). Every given
  enters: m1, m4 through the drive and A, m2 through T2, m3 through T3 and its weight, R2 and R3
  through the cage's arm R2 + R3 and angle (the planet's weight); without the weight of the planet
  (a horizontal gear) R2 and R3 would both cancel, which is why the gear is taken as vertical.
assumed:
  R4: {value: 6, unit: cm, why: "uniform disk block: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 16"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, R3: m, R4: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: ring, mass: 0, shape: ring, radius: "R2 + 2*R3"}
    - {name: cage, mass: 0}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4, shape: disk, radius: R4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: ring, x: 0, y: 0, rotates: false}
    - {kind: fixed, body: cage, x: 0, y: 0}
    # planet 3 hangs below O on the cage arm R2 + R3
    - {kind: carried, body: "3", carrier: cage, radius: "R2 + R3", angle: 270}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, carrier: cage}
    - {kind: gear, a: ring, ra: "R2 + 2*R3", b: "3", rb: R3, external: false, carrier: cage}
    # load 1 hangs from the axle of the movable block 4, below and left of the gear
    - {kind: slides, body: "1", x: "-R2 - R4", y: -1.3, angle: 270, coordinate: s1}
    - {kind: slides, body: "4", x: "-R2 - R4", y: -0.8, angle: 270, rotates: true}
    - kind: thread
      name: "4-1 (load on the block's axle)"
      segments:
        - {a: {body: "4"}, b: {body: "1"}, angle: 270}
    - kind: thread
      name: "2-4-ceiling"
      segments:
        - {a: {body: "2", radius: R2, side: right}, b: {body: "4", radius: R4, side: left}, angle: 270}
        - {a: {body: "4", radius: R4, side: left}, b: {}, angle: 90}
  forces: []
