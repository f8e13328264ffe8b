# Task 8.6: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.6"
title: "Lagrange's equations of a mechanical system with two degrees of freedom"
statement: >-
  The mechanical system shown moves under the action of the constant forces P and couples M
  given, or under gravity alone. Make up its differential equations of motion in the
  generalized coordinates q1, q2 given (x and φ are absolute coordinates, ξ is a relative one)
  by Lagrange's equations of the second kind and, where they integrate in closed form, find the
  laws q1(t), q2(t) for the initial conditions given. Neglect the masses of the threads,
  rolling friction and resistance in the bearings; wheels roll without slipping. Wheels whose
  radius of gyration is not given are solid homogeneous disks; cages (cranks) are thin
  homogeneous rods. The viscous resistance R = -b v acts on the relative velocity v of bodies
  1 and 2. Masses are multiples of m; keep every letter (m, r, g, P, M, f, b …) as a letter.
answer_help: >-
  Fill in the answer file next to this sheet. Write the equations as text, one per line (or
  separated by ';'), with the coordinates as named on the sheet (x, xi, phi, phi1, phi2, x1,
  x2) and primes for derivatives: x' is the velocity, x'' the acceleration, e.g.
  "equations: 3*m*x'' + 2*m*xi'' = P - b*xi'; m*x'' + m*xi'' = -b*xi'". Any equivalent
  system is right (scaled, combined, solved for the accelerations). Initial values are the
  letters x0, xi0, xdot0 (ẋ0), xidot0 (ξ̇0), phidot10 (φ̇10). Write a law as an expression in t
  (seconds) and the letters, in metres or radians, e.g. "x_t: P*t^2/(18*m) + xdot0*t".
