# Task 8.6, the worked example (Fig. 123, figure lost), rebuilt from the solution's text.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths as multiples of r or letters.
# Book slips (tests/test_task86.py asserts the true values):
#   * T is printed (m/16)[75 ẋ1² + …]: the sum of the printed T1…T7 is 91 ẋ1² (T3 = m ẋ1², the
#     heavy thread's kinetic energy, is left out of the total), so the first equation's 75/8 m ẍ1
#     is 91/8 m ẍ1;
#   * δA(m3 g) is printed (m3 g/L)(x1 + l0/2) δx1; the hanging part is l0 + x1 long, so the work
#     is (m3 g/L)(x1 + l0) δx1 (the final equation's "2 l0/L" is right);
#   * hence n, c, a and k of the reduced equation change (printed n = 0.0538 b/m, c = 0.215 g/L).
task: "8.6"
variant: "example"
title: "Load 1 on a heavy thread over block 4 drives block 6 and wheel 7 on the moving body 2"
picture: >-
  Load 1 hangs on the right of a fixed block 4. The heavy thread 3 runs up over block 4, left
  through the damper body 5 (resistance R = -b v5), and over the top of block 6, whose axle is
  fixed in body 2; it leaves block 6 down to the left along a 30° face of body 2 and is wound on
  the top of wheel 7, which rolls on that face. Body 2 slides on a smooth horizontal floor; the
  force P pushes it to the left. A couple M acts on block 6.
assumptions:
  - "As in the solution: the face of body 2 under wheel 7 is inclined at α = 30°; wheel 7 has radius r/2; blocks 4 and 6 have radius r; all wheels are solid homogeneous disks."
  - "x1 is the drop of load 1, x2 the travel of body 2 to the left (in the sense of P)."
  - "Thread 3 is heavy (m3 = 2m, length L): all its points move at ẋ1; its hanging part is l0 + x1 long (the potential of a spring of stiffness -m3 g/L stretched by l0). Its sagging is not considered."
  - "Body 5 slides on a horizontal guide in the horizontal branch of the thread; body 2 slides without friction."
reasoning: >-
  The solution fixes the kinematics: v1 = v5 = v3 = ẋ1, v2 = v6 = ẋ2, ω4 = ẋ1/r; the thread
  moves relative to block 6 at ẋ1 + ẋ2 (so block 6 is carried away from block 4 while the
  branch runs toward it), ω6 = (ẋ1 + ẋ2)/r; wheel 7 rolls up the face with the relative speed of
  its centre (ẋ1 + ẋ2)/2 at 150° to the transport velocity ẋ2 (v7² as printed), ω7 = (ẋ1 + ẋ2)/r.
  T = (m/16)[91 ẋ1² + (99 − 4√3) ẋ2² + 2(11 − 2√3) ẋ1ẋ2]. Q1 = 2.75 mg − b ẋ1 − M/r +
  (2mg/L)(x1 + l0), Q2 = P − mg/4 − M/r. The equations are linear with constant coefficients;
  damping and stiffness act on x1 only, so x1 follows a scalar equation and x2 by integration.
letters: {L: "length of thread 3", l0: "initial length of the hanging part of thread 3"}
check_values: {m: 1.0, r: 0.1, L: 2.0, l0: 0.5, P: 30.0, M: 1.0, b: 5.0, xdot20: 1.0}
law_horizon: 1.0
assumed:
  alpha: {value: 30, unit: deg, why: "α = 30° in the solution", changes_answer: true}
scene:
  title: "8.6 worked example (Fig. 123)"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, m6: kg, m7: kg, r: m, L: m, l0: m,
               P: N, M: N*m, b: N*s/m, alpha: deg}
  coordinates: [x1, x2]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3}
    - {name: "4", mass: m4, shape: disk, radius: r}
    - {name: "5", mass: m5}
    - {name: "6", mass: m6, shape: disk, radius: r}
    - {name: "7", mass: m7, shape: disk, radius: r/2}
  connections:
    - {kind: fixed, body: "4", x: 0, y: 0}
    - {kind: slides, body: "1", x: r, y: -l0, angle: 270, coordinate: x1}
    - {kind: slides, body: "5", x: -3*r, y: r, angle: 0}
    - {kind: slides, body: "3", x: -5*r, y: r, angle: 0}
    - {kind: attached, body: "3", to: "5", along: 0}
    - {kind: slides, body: "2", x: -8*r, y: -2*r, angle: 180, coordinate: x2}
    - {kind: carried, body: "6", carrier: "2", radius: 2*r, angle: 90}
    # Wheel 7 touches the thread leaving block 6 at 30°: its centre 3r down the thread from
    # block 6's tangent point and r/2 off the line (on the face of body 2).
    - {kind: rolls, body: "7", carrier: "2", angle: alpha, radius: r/2,
       x: "-33*r/4 - 3*sqrt(3)*r/2", y: "sqrt(3)*r/4 - 3*r/2"}
    - kind: thread
      name: "3"
      segments:
        - {a: {body: "7", radius: r/2, side: left}, b: {body: "6", radius: r, side: left}, angle: alpha}
        - {a: {body: "6", radius: r, side: left}, b: {body: "5"}, angle: 0}
        - {a: {body: "5"}, b: {body: "4", radius: r, side: left}, angle: 0}
        - {a: {body: "4", radius: r, side: left}, b: {body: "1"}, angle: 270}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 180}
    # θ6 = -(x1 + x2)/r: a counter-clockwise M opposes the rotation, δA = -(M/r)(δx1 + δx2).
    - {kind: couple, body: "6", moment: M}
    - {kind: viscous, body: "5", b: b}
    # The hanging part of thread 3 (length l0 + x1, weight m3 g/L per metre).
    - {kind: spring, name: thread, body: "1", c: -m3*g/L, angle: 270, static_extension: l0,
       drawn: false}
