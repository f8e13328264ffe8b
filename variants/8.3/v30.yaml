# Task 8.3, variant 30: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis of the pinion 3 and the wheel 4 at (0, 0).
task: "8.3"
variant: "30"
title: "A winch: the force P on the wheel 4 turns the pinion 3, which drives the gear 2 and the drum 1 holding the load Q"
picture: >-
  The shaft 1 (a drum of radius r1) carries the gear 2 (radius r2) and turns about a fixed
  horizontal axis; the load Q hangs on a thread wound on the drum's right side. The pinion 3
  (radius r3) on the right meshes with the gear 2; the wheel 4 (radius r4) is fixed on the axle of
  the pinion. The force P acts vertically downwards at the right end of the horizontal diameter of
  the wheel 4 (a rope pulled down) and holds the load.
configuration:
  - "the axes of the two shafts are horizontal and at one level, the pinion 3 and the wheel 4 to the right of the gear 2"
  - "the thread hangs vertically from the right of the drum 1; P is vertical, downwards, tangent to the wheel 4 at its right"
assumptions:
  - "The mechanism lies in a vertical plane (the statement, variant 30): the weight Q of the load does work; the weights of the shafts and gears do not (fixed axes)."
  - "The gears do not slip; the thread is inextensible and does not slip on the drum."
  - "Which wheel meshes with which is not given (the figure is lost): as in the worked example, r1 is the drum and r2 the gear on one shaft, r3 the pinion meshing with it and r4 the wheel on the pinion's axle."
reasoning: >-
  The row gives four radii, P and asks for Q, in a vertical plane: a single gear pair with a drum
  for the load and a wheel for the force makes every radius enter (in a train of four gears with
  P and Q at the rims of the end gears, r1 and r4 would cancel). When the load sinks by δs, the
  shaft 1 and the gear 2 turn by δs/r1 (clockwise), the pinion 3 and the wheel 4 by
  r2 δs/(r1 r3) (counter-clockwise), and the point of P rises by r2 r4 δs/(r1 r3). Then
  Q δs − P r2 r4 δs/(r1 r3) = 0 gives Q = P r2 r4/(r1 r3) = 600·0.36·0.20/(0.15·0.10) = 2880 N.
hand: "P*r2*r4/(r1*r3)"
scene:
  title: "8.3 variant 30"
  parameters: {r1: m, r2: m, r3: m, r4: m, P: N, Q: N}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: r2}
    - {name: "3", mass: 0, shape: disk, radius: r4}
    - {name: "Q", mass: Q/g}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: fixed, body: "1", x: -(r2 + r3), y: 0}
    - {kind: gear, a: "1", ra: r2, b: "3", rb: r3}
    # q: the drop of the load (m); the thread leaves the drum's right side vertically.
    - {kind: slides, body: "Q", x: -(r2 + r3) + r1, y: -(r2 + r4), angle: 270, coordinate: q}
    - kind: thread
      name: "1-Q"
      segments: [{a: {body: "1", radius: r1, side: left}, b: {body: "Q"}, angle: 270}]
  forces:
    # P at the right end of the wheel 4's horizontal diameter, vertically downwards.
    - {kind: force, body: "3", magnitude: P, angle: 270, radius: r4, at: 0}
