# Task 8.4, variant 8: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "8"
title: "Roller 3 rolls down an incline on drum R of step pulley 2; drum r drags weight 1 along a rough table"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis between a horizontal table on the left and a plane inclined at α = 60° on the right. Weight
  1 lies on the rough table (friction coefficient f); its horizontal thread runs to the top of
  drum r. The roller 3, a solid cylinder, rolls without slipping down the incline; a thread tied
  to its axle and parallel to the incline leaves the upper right of drum R.
assumptions:
  - "Body 3 is a solid homogeneous cylinder rolling without slipping (no radius of gyration is given); its radius cancels. Rolling friction is neglected, as the statement says."
  - "The incline angle α = 60° is not in the table; it is the worked example's angle (Fig. 114). The system moves for any α above 3.8° (6 sin α > 0.4)."
  - "The table is horizontal and weight 1's thread is parallel to it (normal force G1); the roller's thread is parallel to the incline; the threads do not slip on the drums."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  Same data as variants 6 and 7 (G1 = G3 = 2G, R/r = 3, i2x = 2r, f = 0.2); here body 3 is a
  roller (a solid cylinder, no i3) and the friction acts on weight 1, which slides on a
  horizontal table while the roller, rolling down an incline (α = 60°, the example's angle),
  drags it through the step pulley. The roller's pull G3 sin α on drum R, 3·2G·0.8660 = 5.196 G
  per unit travel of weight 1, beats the friction f G1 = 0.4 G, so the roller descends from rest.
  With q the travel of weight 1 toward the pulley, ω2 = q'/r, v3 = q' R/r = 3q', ω3 = v3/R3:
  A = m1 + m2 i2²/r² + (3/2) m3 (R/r)² = 2 + 4 + 27 = 33 m, driving generalized force
  3 G3 sin α − f G1 = (5.196 − 0.4) G = 4.796 G, so a1 = 4.796 g/33 = 1.426 m/s² (the roller's
  centre: 4.277 m/s²); cutting the thread at weight 1, T(1-2) = f G1 + m1 a1 = (0.4 + 0.2907) G =
  0.6907 G. Every given enters: G1, G2, G3, R/r, i2x and f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: 10, unit: cm, why: "uniform cylinder rolling without slipping: its radius cancels", changes_answer: false}
  alpha: {value: 60, unit: deg, why: "the incline of the worked example (Fig. 114); the table gives no angle", changes_answer: true}
scene:
  title: "8.4 variant 8"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, R3: m, alpha: deg, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.65, y: r, angle: 0, coordinate: q}
    - kind: rolls
      body: "3"
      x: "R_over_r*r*sin(alpha*pi/180) + 0.5*cos(alpha*pi/180)"
      y: "R_over_r*r*cos(alpha*pi/180) - 0.5*sin(alpha*pi/180)"
      angle: "360 - alpha"
      radius: R3
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "1"}, b: {body: "2", radius: r, side: left}, angle: 0}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: R_over_r*r, side: left}, b: {body: "3"}, angle: "360 - alpha"}]
  forces:
    - {kind: friction, body: "1", f: f}
