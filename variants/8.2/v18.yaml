# Task 8.2, variant 18: a reconstruction (the figure is lost). The row's numbers are in table.yaml
# (OCR copy A of the row for m2, R2, i2 and α; see the doubts recorded there and the reasoning below).
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "18"
title: "Load 1 slides down the α-plane and turns sun wheel 2 of a planetary gear; planet 3 rolls inside a fixed ring"
picture: >-
  A planetary gear stands in a vertical plane. Sun wheel 2 (radius R2, radius of gyration i2)
  turns about the fixed horizontal axle O; a thread wound on it at R2 (on its front face, clear of
  the ring gear) runs down parallel to a rough plane inclined at α = 60° (left of the gear) to
  load 1, which slides down the plane. Planet 3 (a homogeneous disk of radius R3) meshes with sun
  2 and with the fixed internal ring gear of radius R2 + 2 R3 = 55 cm; its axle is carried by the
  massless cage O C3 of length R2 + R3 = 40 cm, which turns freely about O. In the initial state
  the cage hangs straight down (planet 3 at its lowest point). When load 1 has moved s = 0.2π m,
  sun 2 has turned by s/R2 = 0.8π and the cage by s/(2(R2 + R3)) = π/4 = 45°.
assumptions:
  - "Sun wheel 2 has the given radius of gyration i2 (copy A of the row: R2 = 25 cm, i2 = 22 cm, m2 = 2m); planet 3 is a homogeneous disk (no i3 given). The thread is wound on wheel 2 at the radius R2 (no second radius is given) and does not slip."
  - "The fixed ring gear is internal with radius R2 + 2 R3 = 55 cm (fixed by the geometry of the mesh, not an extra datum); the cage is massless (the row's note)."
  - "The gear stands in the vertical plane of the figure, so the weight of planet 3 works as the cage turns; in the initial state the cage hangs vertically down (planet 3 at rest in its lowest position)."
  - "Sliding friction acts on load 1 (f = 0.15); no rolling friction (variant 18 is not in that list); the gears mesh without loss."
reasoning: >-
  The row gives α and f (load 1 slides on a rough α-plane), wheel 2 with R2 and i2 (a wheel on a
  fixed axle, driven by the thread), a planet 3 = m with R3 only, and the note "neglect the mass
  of the cage": the planetary gear of row 5, whose sun 2 is driven by the thread and whose planet
  3 rolls in a fixed ring of radius R2 + 2 R3. s = 0.2π m = (π/4)·2 (R2 + R3) contains the cage arm
  R2 + R3 = 40 cm: the cage turns through φc = s/(2(R2 + R3)) = π/4. Kinematics: ω2 = v1/R2; the
  planet's contact with the fixed ring is its instantaneous centre, so v_C3 = v1/2, ω3 =
  v1/(2 R3), ωc = v1/(2 (R2 + R3)). T = A v1²/2 with A = m1 + m2 i2²/R2² + m3 (1/4 + 1/8) =
  1 + 2·0.7744 + 0.375 = 2.9238 m, constant. Work: m1 g s (sin α − f cos α) = 0.62832·0.79103 g
  = 0.49702 m g·m; the planet rises by (R2 + R3)(1 − cos 45°) = 0.40·0.29289 = 0.11716 m, work
  −0.11716 m g·m; W = 0.37986 m g·m = 3.7264 J per kg, v1 = √(2W/A) = √2.5490 = 1.597 m/s.
  Equation of motion: A a1 = m1 g (sin α − f cos α) − m3 g sin φc (R2 + R3) dφc/ds = g (0.79103 −
  0.5 sin 45°) = g·0.43747 = 4.2916 N per kg, a1 = 4.2916/2.9238 = 1.468 m/s² at the end; at rest
  a1(0) = 0.79103 g/2.9238 = 2.654 m/s² > 0, and the planet's resistance never exceeds m3 g/2 <
  0.791 m g, so the system starts and keeps moving. Every given enters: α, f, m1 through the
  drive, m2, i2, R2 through T2, m3 through T3 and its weight, R2 and R3 through the arm R2 + R3.
  Copy B of the row (m2 = 5m, R2 = 55, i2 = 32 cm) would make wheel 2 a 55 cm ring around a fixed
  25 cm sun (same gear set) and give v1 = 1.559 m/s, a1 = 1.399 m/s²; table.yaml records why copy
  A was chosen.
scene:
  title: "8.2 variant 18"
  parameters: {m1: kg, m2: kg, m3: kg, R2: m, i2: m, R3: m, alpha: deg, f: ""}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: ring, mass: 0, shape: ring, radius: "R2 + 2*R3"}
    - {name: cage, mass: 0}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: ring, x: 0, y: 0, rotates: false}
    - {kind: fixed, body: cage, x: 0, y: 0}
    # planet 3 hangs below O on the cage arm R2 + R3
    - {kind: carried, body: "3", carrier: cage, radius: "R2 + R3", angle: 270}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, carrier: cage}
    - {kind: gear, a: ring, ra: "R2 + 2*R3", b: "3", rb: R3, external: false, carrier: cage}
    # load 1 slides down the plane (direction 180° + α), 1.2 m from the thread's tangent point
    - {kind: slides, body: "1", x: -0.8165, y: -0.9142, angle: "180 + alpha", coordinate: s1}
    - kind: thread
      name: "1-2"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
  forces:
    - {kind: friction, body: "1", f: f}
