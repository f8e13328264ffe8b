# Task 8.5, variant 18: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "18"
title: "Load 1 over block 2 lifts the movable disk 4, whose axle is tied to the floor by a spring"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). From the left of block 2 the thread goes down, passes under the movable disk 4 and rises
  to a fixed point of the ceiling; both branches at disk 4 are vertical. A vertical spring joins
  the axle of disk 4 to the floor below. At rest the spring is stretched.
assumptions:
  - "The row gives m1, m2, m3,4,5 and c only and no l, i_x, i'_x or r4: the body of the shared mass column is taken as the solid disk 4, used as a movable block (its radius r4 cancels)."
  - "Block 2 and disk 4 are solid homogeneous disks; their radii cancel (drawn sizes only)."
  - "The thread is weightless, inextensible and does not slip; its branches and the spring stay vertical."
reasoning: >-
  A mass of a third body and no dimension point to a block whose radius cancels: disk 4 hung in a
  loop of the thread is the classical movable block. The left branch rises by y, the other end is
  fixed, so the centre of disk 4 rises y/2 and ω4 = ẏ/(2 r4); ω2 = ẏ/r2. A = m1 + m2/2 +
  m4 (1/4 + 1/8) = 1 + 1 + 0.375 = 2.375 kg. The spring (axle to floor) stretches by λ = y/2, so
  C = c/4 = 1000 N/m; statics 2 G1 = G4 + c f_st gives f_st = 2.45 mm (stretched), which with the
  first-order weights clears the linear terms of Π. k = sqrt(1000/2.375) = 20.52 1/s, T = 0.3062 s.
  Every given enters: m1, m2, m4 through A, c through C; y0 = 0, ẏ0 = 6 cm/s give a = ẏ0/k = 0.2924 cm.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
  r4: {value: 6, unit: cm, why: "solid disk 4 (the row gives no r4): its radius cancels", changes_answer: false}
cancels:
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
  r4: "a solid disk block: v_C = ẏ/2, ω4 = v_C/r4, T4 = (3/8) m4 ẏ², whatever r4"
scene:
  title: "8.5 variant 18"
  parameters: {m1: kg, m2: kg, m345: kg, c: N/m, r2: m, r4: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "4", mass: m345, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    # disk 4 hangs under the left of block 2: its left rim is below x = -r2
    - {kind: slides, body: "4", x: r4 - r2, y: -0.5, angle: 90, rotates: true}
    - kind: thread
      name: "2-4-ceiling"
      segments:
        - {a: {body: "2", radius: r2, side: right}, b: {body: "4", radius: r4, side: right}, angle: 270}
        - {a: {body: "4", radius: r4, side: right}, b: {}, angle: 90}
  forces:
    # the anchor on the floor below the axle: e points up (from anchor to the axle)
    - {kind: spring, name: c, body: "4", angle: 90, c: c}
