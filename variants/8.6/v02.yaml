# Task 8.6, variant 2: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "2"
title: "Drum 1 driven by the moment M winds up a belt on which cylinder 2 hangs and unwinds"
picture: >-
  Drum 1 (a solid disk of radius r) turns about a fixed horizontal axle; the couple M acts on
  it counter-clockwise, winding up a flat belt that leaves the right side of the drum and hangs
  vertically. The lower part of the belt is wound on the homogeneous cylinder 2 (radius r),
  which hangs on it straight below the drum and unwinds as it falls (the belt leaves the right
  side of the cylinder). φ is the angle of the drum (counter-clockwise, with M); x is the
  depth of the axis of cylinder 2 below the axis of the drum; at the start the cylinder is at
  rest at the depth x = x0.
assumptions:
  - "Drum 1 and cylinder 2 are solid homogeneous disks (no i given), both of radius r; the belt is weightless (the row's note), inextensible, and does not slip; its free part stays vertical."
  - "x is measured downwards from the drum's axis (x0 is the initial depth of the cylinder's axis); the equations do not contain x itself, so its origin only shifts the law x(t) by a constant. Everything starts from rest."
  - "No friction in the drum's bearing."
reasoning: >-
  Two masses, one moment M, the coordinates φ (absolute angle) and x, a nonzero initial x0 and
  'neglect the mass of the belt': a drum driven by M and a body moving with the belt but with a
  freedom of its own; a cylinder hanging on a belt wound on the driven drum (a Maxwell wheel)
  is the simplest. Kinematics: the belt's vertical branch rises at r φ̇, the axis of cylinder 2
  falls at ẋ, so ω2 = (ẋ + r φ̇)/r. T = ½[(m r²/2) φ̇² + 3m ẋ² + (3m r²/2)(ẋ + r φ̇)²/r²] =
  ½[2 m r² φ̇² + 3 m r φ̇ẋ + 4.5 m ẋ²]. Q_φ = M, Q_x = m2 g = 3 m g. Equations:
  2 m r² φ̈ + 1.5 m r ẍ = M;  1.5 m r φ̈ + 4.5 m ẍ = 3 m g. Linear with constant coefficients:
  φ̈ = 2 (M − m g r)/(3 m r²), ẍ = 2 (4 m g r − M)/(9 m r); φ = (M − m g r) t²/(3 m r²),
  x = x0 + (4 m g r − M) t²/(9 m r). The belt stays taut for any M: its tension is
  3 m (g − ẍ) = m (g/3 + 2M/(3 m r)) > 0.
check_values: {m: 1.0, r: 0.1, M: 3.0, x0: 0.1}
law_horizon: 1.0
scene:
  title: "8.6 variant 2"
  parameters: {m1: kg, m2: kg, r: m, M: N*m}
  coordinates: [phi, x]
  vertical: true
  bodies:
    - {name: "1", mass: m1, shape: disk, radius: r}
    - {name: "2", mass: m2, shape: disk, radius: r}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0, coordinate: phi}
    - {kind: slides, body: "2", x: 0, y: -5*r, angle: 270, rotates: true, coordinate: x}
    - kind: thread
      name: belt
      segments:
        - {a: {body: "1", radius: r, side: left}, b: {body: "2", radius: r, side: left}, angle: 270}
  forces:
    - {kind: couple, body: "1", moment: M}
