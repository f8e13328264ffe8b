# Task 8.3, variant 18: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the centre of the movable block at (0, 0).
task: "8.3"
variant: "18"
title: "A movable stepped block (weight P) hung on a thread and a spring, carrying the load Q on its drum"
picture: >-
  The movable block of radius r2 (weight P) has a drum of radius r1 fixed on it. It hangs on two
  vertical branches: on the left, a thread wound on the block's rim and tied to the ceiling; on
  the right, a thread wound on the rim the other way and tied to a spring hung from the ceiling,
  stretched by h. The load Q hangs on a thread wound on the drum, leaving it on the right.
configuration:
  - "all the threads and the spring are vertical: the ceiling thread leaves the block's rim on the left, the spring's thread on the right (at r2 from the centre), the load's thread the drum on the right (at r1)"
assumptions:
  - "The mechanism is in a vertical plane (the statement, variant 18): the weights P of the block with its drum and Q of the load do work."
  - "The spring is stretched by h (the table says nothing; a spring holding a hanging block is stretched): it pulls the right branch up."
  - "The threads are inextensible and do not slip on the rims; the spring's thread is short, so its end moves with the rim point at r2 on the right (to first order). The block's centre moves vertically (the branches are vertical)."
reasoning: >-
  The row gives the block of radius r2 with its weight P, a second radius r1, the load Q and the
  stiffness c, and asks for h: a movable block on which r1 and r2 both count is a stepped block.
  The ceiling thread's tangent point on the left is the instantaneous centre. If the centre
  rises δs, the block turns by δs/r2; the load (at r1 + r2 from the instantaneous centre) rises
  (r1 + r2) δs/r2, the spring's point on the right (at 2 r2) rises 2 δs. Then
  −P δs − Q (r1 + r2) δs/r2 + c h·2 δs = 0, so h = (P r2 + Q (r1 + r2))/(2 c r2)
  = (200·0.3 + 200·0.5)/(2·10000·0.3) m = 160/6000 m = 2.667 cm (stretched).
hand: "(P*r2 + Q*(r1 + r2))/(2*c*r2)"
scene:
  title: "8.3 variant 18"
  parameters: {r1: m, r2: m, Q: N, P: N, c: N/m, h: m}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "2", mass: P/g, shape: disk, radius: r2}
    - {name: "Q", mass: Q/g}
  connections:
    # q: the rise of the block's centre (m).
    - {kind: slides, body: "2", x: 0, y: 0, angle: 90, rotates: true, coordinate: q}
    # The ceiling thread: from its fixed end down to the block's left rim (the rim is on the right of the downward segment).
    - kind: thread
      name: "ceiling-2"
      segments: [{a: {}, b: {body: "2", radius: r2, side: right}, angle: 270}]
    # The load hangs from the drum's right side (the left of the downward segment).
    - {kind: slides, body: "Q", x: r1, y: -(2*r2), angle: 270}
    - kind: thread
      name: "2-Q"
      segments: [{a: {body: "2", radius: r1, side: left}, b: {body: "Q"}, angle: 270}]
  forces:
    # The spring hangs from the ceiling (its direction from the anchor to the rim point: downwards).
    - {kind: spring, name: "F", body: "2", radius: r2, at: 0, c: c, angle: 270, static_extension: h}
