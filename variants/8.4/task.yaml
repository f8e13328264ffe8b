# Task 8.4: the statement printed on every sheet (the book's text, lightly edited for clarity).
task: "8.4"
title: "The general equation of dynamics applied to a system with one degree of freedom"
statement: >-
  For the mechanical system shown, determine the accelerations of the weights and the tensions of
  the threads on which the weights hang. Neglect the masses of the threads, rolling friction and
  resistance in the bearings. The system starts moving from rest. Radii of gyration are about the
  central axes normal to the plane of the figure; pulleys and blocks without a radius of gyration
  are solid homogeneous disks. The coefficient of friction is the same for sliding on a plane and
  for the braking shoe. Gravity forces are multiples of G. Take g = 9.81 m/s².
answer_help: >-
  Write each answer after its name. Accelerations are numbers with a unit (magnitudes, in the
  direction the system really moves); tensions are multiples of G. Find the true direction of
  motion first: friction opposes it. Give at least three significant figures; answers within 1 %
  of the reference are correct.
# One example per answer name (a pattern such as a* matches every name it fits); the sheet
# prints those of the answers it asks for. {name} is the answer's name, {q1}, {q2} the coordinates.
answer_examples:
  "a*": >-
    `{name}: 2.97 m/s^2`
  "T_*": >-
    `{name}: 0.93 G`
