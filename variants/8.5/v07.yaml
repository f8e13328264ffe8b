# Task 8.5, variant 7: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the centre of block 4 at (0, 0).
task: "8.5"
variant: "7"
title: "Movable block 4 in a loop hung from the ceiling and a spring; rod 6 and load 1 hang from its axle"
picture: >-
  Disk 4 is a movable block hanging in a loop of thread: the left branch is tied to the ceiling,
  the right branch goes up to a vertical spring hung from the ceiling. A horizontal rod 6 (a
  traverse) hangs by its middle from the axle of block 4, and load 1 hangs from the middle of the
  rod; all the branches are vertical. At rest the spring is stretched and carries half the weight
  of bodies 1, 4 and 6.
assumptions:
  - "Body 4 (the m3, m4, m5 column: no i_x, i'_x or r4 given) is a solid homogeneous disk; its radius (not given) cancels."
  - "Rod 6 stays horizontal and moves in translation with the axle of block 4 (it hangs by its middle, loads symmetric), so its length (not given) does not enter."
  - "The branches of the thread and the spring stay vertical; the thread does not slip on block 4."
reasoning: >-
  The row gives m1, a mass in the m3, m4, m5 column without i_x, i'_x or r4, m6 without l and c:
  neither the disk's radius nor the rod's length may matter, so the disk is a solid movable block
  (its radius cancels) and the rod translates. Load 1, the rod and the axle of block 4 move down by
  y, block 4 turns by y/r4 (it rolls on the fixed left branch), and the right branch with the spring
  end moves down by 2y. A = m1 + m6 + m4 + m4/2 = 1 + 2 + 3 = 6 kg, C = c·2² = 4c = 16000 N/m (the
  weights move linearly in y, so they add nothing to C; the static equation 2c f_st = G1 + G4 + G6
  removes them). Then k = sqrt(16000/6) = 51.64 1/s, T = 0.1217 s. Every given enters: m1, m4, m6 in
  A, c in C.
assumed:
  r4: {value: 10, unit: cm, why: "solid movable block: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.5 variant 7"
  parameters: {m1: kg, m345: kg, m6: kg, c: N/m, r4: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "4", mass: m345, shape: disk, radius: r4}
    - {name: "6", mass: m6}
  connections:
    - {kind: slides, body: "1", x: 0, y: -0.5, angle: 270, coordinate: y}
    - {kind: slides, body: "4", x: 0, y: 0, angle: 270, rotates: true}
    - {kind: slides, body: "6", x: 0, y: -0.25, angle: 270}
    - kind: thread
      name: "ceiling-4 (left branch)"
      segments: [{a: {}, b: {body: "4", radius: r4, side: right}, angle: 270}]
    - kind: thread
      name: "4-6"
      segments: [{a: {body: "4"}, b: {body: "6"}, angle: 270}]
    - kind: thread
      name: "6-1"
      segments: [{a: {body: "6"}, b: {body: "1"}, angle: 270}]
  forces:
    # The right branch leaves block 4 at the right end of its horizontal diameter and goes up to
    # the spring hung from the ceiling: e points down (from the anchor to the block).
    - {kind: spring, name: K, body: "4", radius: r4, at: 0, angle: 270, c: c}
