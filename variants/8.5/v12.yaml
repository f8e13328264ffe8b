# Task 8.5, variant 12: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "12"
title: "Load 1 over block 2 pulls the lower end of a pendulum rod 6; a horizontal spring holds that end"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed axis). The
  thread goes over block 2 and runs horizontally to the left, to the lower end B of rod 6, which
  hangs vertically from a fixed hinge O at its upper end. A horizontal spring joins B to a wall on
  the left; at rest it is stretched and balances the pull G1 of the thread (the vertical rod's
  weight has no moment about O).
assumptions:
  - "Block 2 is a solid homogeneous disk on a fixed axis; its radius (not given) cancels."
  - "Rod 6 is thin and homogeneous, hinged at its upper end, vertical at rest."
  - "The horizontal branch of the thread and the spring stay horizontal (small vibrations); the thread does not slip."
reasoning: >-
  The row gives block 2, rod 6 (l), c and no radius, so the rod must be driven through its end (so
  the block's radius cancels): the thread over block 2 pulls the lower end B of a pendulum rod. B
  moves with the load, φ6 = y/l, so A = m1 + m2/2 + (m6 l²/3)/l² = m1 + m2/2 + m6/3 = 1 + 1 + 1 =
  3 kg. The spring stretches by λ = l sin φ6 ≈ y (c) and the rod's centre rises by
  (l/2)(1 − cos φ6) = y²/(4l) (+G6/(2l)): C = c + G6/(2l) = 2000 + 29.43 = 2029.4 N/m; the static
  equation c f_st = G1 removes G1. Then k = sqrt(2029.4/3) = 26.01 1/s, T = 0.2416 s. Every given
  enters: m1, m2, m6 in A, m6 and l in C (the pendulum term), c in C.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk on a fixed axis: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.5 variant 12"
  parameters: {m1: kg, m2: kg, m6: kg, l: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "O", mass: 0}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    # The hinge O of the rod (a massless axle): the rod is welded to it, so it turns about O.
    - {kind: fixed, body: "O", x: -0.5, y: r2 + l}
    - {kind: carried, body: "6", carrier: "O", radius: l/2, angle: 270, rigid: true}
    - kind: thread
      name: "6-2-1"
      segments:
        # B, the rod's lower end, is the point of the hinge body O at distance l below its axis.
        - {a: {body: "O", radius: l, side: right}, b: {body: "2", radius: r2, side: left}, angle: 0}
        - {a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}
  forces:
    # B is l/2 below the rod's centre; the anchor on the left wall: e points right.
    - {kind: spring, name: B, body: "6", radius: l/2, at: 270, angle: 0, c: c}
