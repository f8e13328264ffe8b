# Fresh data per student (dynagrade generate --fresh): which numbers of a row change, and how.
# A varied cell is drawn within ±spread of the book value and rounded (step in the unit of the
# column; for a multiple of m or G in units of the book denominator; or figures = significant
# figures).  Null, zero and non-numeric cells stay as printed, and so does a cell the variant
# sheet text quotes (quoted).  A candidate is kept only if every check of the task passes on it.
# Every column of the rows is either varied or fixed, with why.  Schema: dynagrade/fresh.py.
# Task 8.6 is symbolic (P, M, f, b, r are letters): only the masses, multiples of m, are numbers.
task: "8.6"
tries: 60
vary:
  m1: {kind: multiple, spread: 0.3, step: "1/2"}
  m2: {kind: multiple, spread: 0.3, step: "1/2"}
  m3: {kind: multiple, spread: 0.3, step: "1/2"}
  m4: {kind: multiple, spread: 0.3, step: "1/2"}
  m5: {kind: multiple, spread: 0.3, step: "1/2"}
  m6: {kind: multiple, spread: 0.3, step: "1/2"}
  m7: {kind: multiple, spread: 0.3, step: "1/2"}
fixed:
  variant: "the variant's id: the figure and the scene it names"
  i2y: "a radius of gyration as an expression in r: part of the drawn body"
  i3y: "a radius of gyration as an expression in r: part of the drawn body"
  P: "forces are symbols, not numbers"
  M: "moments are symbols, not numbers"
  f: "a symbolic coefficient (or a printed zero: no friction)"
  b: "a symbolic coefficient of viscosity"
  q1: "the recommended coordinate, as printed"
  q2: "the recommended coordinate, as printed"
  q10: "initial values are symbols or zero"
  q20: "initial values are symbols or zero"
  qdot10: "initial values are symbols or zero"
  qdot20: "initial values are symbols or zero"
  supplementary: "the row's text, as printed"
  supplementary_parsed: "relations the text states (m6 = m5): the drawn bodies"
  supplementary_resolved: "the row's text, as resolved"
  notes: "the row's text, as printed"
  corrections: "transcription notes, not data"
  doubts: "transcription notes, not data"
# Variants 5, 12 and 16 reason with the book's masses on the sheet, so they have nothing to vary:
# generate --fresh refuses them (give those students another variant in the roster).
hold:
  "5": {m1: &a5 "the assumptions reason with the book's masses (pulled harder: 2mg on 2m + 2m + m)",
        m2: *a5, m3: *a5, m4: *a5, m5: *a5, m6: *a5}
  "12": {m1: &a12 "the assumptions reason with the book's masses (P < 4 m g (1 - 2f))",
         m2: *a12, m3: *a12, m4: *a12, m5: *a12}
  "16": {m1: &a16 "the assumptions quote the book's masses (the term 8 m g r cos φ)",
         m2: *a16, m3: *a16, m4: *a16, m5: *a16}
  example: {m3: "the assumptions quote it (thread 3 is heavy, m3 = 2m)"}
