# Task 8.6, variant 9: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "9"
title: "Planetary gear in a horizontal plane: cage 1 (moment M1) carries the heavy satellite 3 round the free central gear 2 (moment M2)"
picture: >-
  The mechanism lies in a horizontal plane. Central gear 2 (a solid disk of radius R2 = 2r)
  turns freely about the fixed vertical axle O; the couple M2 acts on it. Cage 1, a thin
  homogeneous rod OA = R2 + r = 3r, turns about the same axle; the couple M1 acts on it.
  Satellite gear 3 (a solid disk of radius r) turns freely on the pin A of the cage and meshes
  externally with gear 2. φ1 is the angle of the cage, φ2 the angle of gear 2, both
  counter-clockwise, as are M1 and M2.
assumptions:
  - "Gears 2 and 3 are solid homogeneous disks (no i given) of radii R2 = 2r and r; the cage OA = R2 + r = 3r is a thin homogeneous rod pivoted at its end O (moment of inertia m1 OA²/3)."
  - "The gears mesh without slipping or loss; no friction in the bearings; the plane is horizontal (statement), so gravity does no work."
  - "M1 and M2 are counter-clockwise, like φ1 and φ2."
reasoning: >-
  Like variant 6 (three masses, M1 at the cage, M2, φ1, φ2, horizontal) but with no radius of
  gyration: the cage 1 and the central gear 2 turn freely about one axle and are driven by M1 and
  M2; satellite 3 (the heaviest, 3m) rolls round gear 2. Willis: R2 (ω2 − ω1) + r (ω3 − ω1) = 0,
  ω3 = 3 φ̇1 − 2 φ̇2; v_A = 3r φ̇1. J1 = m (3r)²/3 = 3 m r², J2 = 2m (2r)²/2 = 4 m r², J3 =
  3m r²/2. T = ½ m r²[(3 + 27 + 27/2) φ̇1² − 18 φ̇1φ̇2 + (4 + 6) φ̇2²]. Q1 = M1, Q2 = M2.
  Equations: (87/2) m r² φ̈1 − 9 m r² φ̈2 = M1;  −9 m r² φ̈1 + 10 m r² φ̈2 = M2. Linear with
  constant coefficients: uniform angular accelerations from rest, φ1 = (10 M1 + 9 M2) t²/(708 m r²),
  φ2 = (18 M1 + 87 M2) t²/(1416 m r²).
check_values: {m: 1.0, r: 0.1, M1: 2.0, M2: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "2*r", why: "radius of central gear 2 (the table gives none)", changes_answer: true}
scene:
  title: "8.6 variant 9"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R2: m, M1: N*m, M2: N*m}
  coordinates: [phi1, phi2]
  vertical: false
  bodies:
    - {name: "1", mass: m1, shape: rod, length: R2 + r}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: O, mass: 0, shape: rod, length: 0}
  connections:
    # the cage: a massless hub O turning about the axle, with rod 1 (its centre at OA/2) welded on
    - {kind: fixed, body: O, x: 0, y: 0, coordinate: phi1}
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi2}
    - {kind: carried, body: "1", carrier: O, radius: (R2 + r)/2, angle: 0, rigid: true}
    - {kind: carried, body: "3", carrier: O, radius: R2 + r, angle: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: r, carrier: O}
  forces:
    - {kind: couple, body: "1", moment: M1}
    - {kind: couple, body: "2", moment: M2}
