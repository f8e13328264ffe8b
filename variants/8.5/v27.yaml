# Task 8.5, variant 27: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "27"
title: "Load 1 over block 2 lifts disk 5 hung in a loop of the thread round its shaft; a spring holds disk 5 from the ceiling"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). From the left of block 2 the thread goes down, passes under the shaft (radius r) of disk 5
  and rises to a fixed point of the ceiling; both branches are vertical. Disk 5 (radius of
  gyration i'_x = 3r/2) is also hung from the ceiling by a vertical spring at its centre. At rest
  the spring is stretched and carries the part of the weight of disk 5 the thread does not.
assumptions:
  - "Disk 5 is a wheel on a shaft: the thread loops round the shaft of radius r, its mass lies farther out (i'_x = 3r/2 > r); r cancels (only i'_x/r enters)."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "The thread is weightless, inextensible and does not slip; its branches and the spring stay vertical."
reasoning: >-
  The row gives m1, m2, m5 with i'_x = 3r/2 and c: load 1 over block 2 driving disk 5 as a movable
  block uses them all. The left branch rises by y and the other end is fixed, so disk 5 rises y/2
  and ω5 = ẏ/(2r); ω2 = ẏ/r2. A = m1 + m2/2 + m5 (1 + i'_x²/r²)/4 = 1 + 1 + 3·3.25/4 = 4.4375 kg.
  The spring (centre to ceiling) shortens by y/2: C = c/4 = 1000 N/m; statics 2 G1 + c f_st = G5
  gives f_st = 2.45 mm (stretched), which clears the linear terms. k = sqrt(1000/4.4375) =
  15.01 1/s, T = 0.4186 s. Every given enters: m1, m2, m5, i'_x through A, c through C; y0 = 0,
  ẏ0 = 6 cm/s give a = ẏ0/k = 0.3997 cm.
assumed:
  r: {value: 4, unit: cm, why: "shaft radius of disk 5 (i'_x = 3r/2): only i'_x/r enters, r cancels", changes_answer: false}
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
cancels:
  r: "v5 = ẏ/2, ω5 = ẏ/(2r), J5 = m5 (3r/2)²: T5 = (13/16) m5 ẏ²/2 whatever r"
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
scene:
  title: "8.5 variant 27"
  parameters: {m1: kg, m2: kg, m345: kg, c: N/m, r: m, ix_prime: m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "5", mass: m345, shape: gyration, gyration: ix_prime}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    # disk 5 hangs under the left of block 2: the left of its shaft is below x = -r2
    - {kind: slides, body: "5", x: r - r2, y: -0.5, angle: 90, rotates: true}
    - kind: thread
      name: "2-5-ceiling"
      segments:
        - {a: {body: "2", radius: r2, side: right}, b: {body: "5", radius: r, side: right}, angle: 270}
        - {a: {body: "5", radius: r, side: right}, b: {}, angle: 90}
  forces:
    # the anchor on the ceiling above the centre of disk 5: e points down (from anchor to centre)
    - {kind: spring, name: c, body: "5", angle: 270, c: c}
