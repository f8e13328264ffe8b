# The screw press of table.yaml, q is the travel of the ram (m, down): virtual work does not depend on the choice, and
# neither may the checks (1e4 N moving 1e-9 m per radian against 4e-5 N on a 0.25 m handle).
task: "8.3"
variant: "press"
title: "A screw press: a handle turns a fine screw that presses the ram down with the force Q"
picture: >-
  A screw stands on a fixed axle O; a handle of length r, rigidly fixed to it, points to the
  right, and the force P at its end pushes up (counter-clockwise). The screw drives the ram
  below it down by its lead p per turn; the ram presses on a part with the force Q (up on the ram).
configuration:
  - "the handle points to the right (0°), the ram is 40 cm below O"
assumptions:
  - "Horizontal plane (weights do no work); the screw is frictionless."
reasoning: >-
  Turning the handle by δφ moves its end by r δφ and the ram by p δφ/2π: P r δφ − Q p δφ/(2π) = 0,
  so P = Q p/(2π r) = 1e4 · 6.283e-9/(2π · 0.25) = 4e-5 N.
hand: "Q*p/(2*pi*r)"
scene:
  title: "screw press (travel)"
  parameters: {Q: N, P: N, r: m, p: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: screw, mass: 0, shape: disk, radius: r}
    - {name: ram, mass: 0}
  connections:
    - {kind: fixed, body: screw, x: 0, y: 0}
    - {kind: slides, body: ram, x: 0, y: -0.4, angle: 270, coordinate: q}
    - {kind: screw, body: ram, turns: screw, pitch: p, angle: 270}
  forces:
    - {kind: force, body: screw, magnitude: P, angle: 90, radius: r, at: 0}
    - {kind: force, body: ram, magnitude: Q, angle: 90}
