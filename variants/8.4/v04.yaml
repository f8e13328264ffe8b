# Task 8.4, variant 4: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "4"
title: "Weight 1 on a rough horizontal table, drawn over pulley 2 by the descending movable block 3"
picture: >-
  Weight 1 lies on a rough horizontal table (friction coefficient f). Its horizontal thread runs
  to the top of the fixed pulley 2 at the table's edge, over it and vertically down from its
  right side, under the movable block 3 and vertically up to a fixed hook. The pulley 2 and the
  block 3 are solid disks of equal radii r2 = r3, so the block's centre is 2 r2 to the right of
  the pulley's axle and the fixed end of the thread 3 r2 to the right.
assumptions:
  - "Pulley 2 and block 3 are solid homogeneous disks (no radii of gyration are given); their radii cancel. r2 = r3 (the row) fixes the drawing."
  - "The table is horizontal (the row gives no angle) and the thread of weight 1 is parallel to it, so the normal force is G1."
  - "Both branches of the loop under block 3 are vertical; the thread does not slip on the pulley or the block."
  - "r2 = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  No R/r and no radius of gyration: bodies 2 and 3 are plain solid disks with equal radii (the
  supplementary r2 = r3), f = 0.2 needs a sliding weight and no angle is given, so weight 1 (G)
  lies on a horizontal table and is the only weight; the heavier disk 3 (2G) is a movable block
  whose descent drags it (a block, not a roller: a roller would need an incline and an angle).
  The block's pull G3/2 = G per unit travel of weight 1 beats the friction f G1 = 0.2 G, so the
  block descends from rest. With q the travel of weight 1 toward the pulley, ω2 = q'/r2,
  v3 = q'/2, ω3 = q'/(2 r3): A = m1 + m2/2 + m3/4 + m3/8 = 1 + 0.5 + 0.5 + 0.25 = 2.25 m, the
  driving generalized force G3/2 − f G1 = 0.8 G, so a1 = 0.8 g/2.25 = 3.488 m/s²; cutting the
  thread at weight 1, T(1-2) = f G1 + m1 a1 = (0.2 + 0.3556) G = 0.5556 G. Every given enters:
  G1, G2, G3 and f.
assumed:
  r2: {value: 10, unit: cm, why: "scale of the drawing: the radii of the solid disks cancel", changes_answer: false}
  r3: {value: "r2", why: "the row's supplementary data: r2 = r3", changes_answer: false}
scene:
  title: "8.4 variant 4"
  parameters: {m1: kg, m2: kg, m3: kg, f: "", r2: m, r3: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "3", mass: m3, shape: disk, radius: r3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.5, y: r2, angle: 0, coordinate: q}
    - {kind: slides, body: "3", x: r2 + r3, y: -0.45, angle: 270, rotates: true}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "1"}, b: {body: "2", radius: r2, side: left}, angle: 0}]
    - kind: thread
      name: "2-3-hook"
      segments:
        - {a: {body: "2", radius: r2, side: left}, b: {body: "3", radius: r3, side: right}, angle: 270}
        - {a: {body: "3", radius: r3, side: right}, b: {}, angle: 90}
  forces:
    - {kind: friction, body: "1", f: f}
