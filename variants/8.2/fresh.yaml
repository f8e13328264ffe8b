# Fresh data per student (dynagrade generate --fresh): which numbers of a row change, and how.
# A varied cell is drawn within ±spread of the book value and rounded (step in the unit of the
# column; for a multiple of m or G in units of the book denominator; or figures = significant
# figures).  Null, zero and non-numeric cells stay as printed, and so does a cell the variant
# sheet text quotes (quoted).  A candidate is kept only if every check of the task passes on it.
# Every column of the rows is either varied or fixed, with why.  Schema: dynagrade/fresh.py.
task: "8.2"
tries: 60
vary:
  m2: {kind: multiple, spread: 0.3, step: "1/2"}
  m3: {kind: multiple, spread: 0.3, step: "1/2"}
  m4: {kind: multiple, spread: 0.3, step: "1/2"}
  m5: {kind: multiple, spread: 0.3, step: "1/2"}
  R2: {kind: length, spread: 0.2, step: "1", quoted: ["R2 =", "R₂ ="]}
  R3: {kind: length, spread: 0.2, step: "1", quoted: ["R3 =", "R₃ ="]}
  r2: {kind: length, spread: 0.2, step: "1", quoted: ["r2 =", "r₂ ="]}
  r3: {kind: length, spread: 0.2, step: "1", quoted: ["r3 =", "r₃ ="]}
  R5: {kind: length, spread: 0.2, step: "1", quoted: ["R5 =", "R₅ ="]}
  i2: {kind: length, spread: 0.2, step: "1", quoted: ["i2 =", "i₂ ="]}
  i3: {kind: length, spread: 0.2, step: "1", quoted: ["i3 =", "i₃ ="]}
  l: {kind: length, spread: 0.2, step: "1", quoted: ["l ="]}
  alpha: {kind: angle, spread: 0.25, step: "5", quoted: ["α =", "alpha ="]}
  beta: {kind: angle, spread: 0.25, step: "5", quoted: ["β =", "beta ="]}
  f: {kind: coefficient, spread: 0.3, step: "0.01", quoted: ["f ="]}
  delta: {kind: length, spread: 0.3, step: "0.01", quoted: ["δ ="]}
fixed:
  variant: "the variant's id: the figure and the scene it names"
  m1: "the unit of the masses (m = m1)"
  s: "the travel is printed as a multiple of π (0.1π m): it stays as printed"
  notes: "the row's text, as printed"
  corrections: "transcription notes, not data"
  doubts: "transcription notes, not data"
hold:
  "18": {m2: "the picture quotes the row (R2 = 25 cm, i2 = 22 cm, m2 = 2m)"}
  "26": {m2: &a26 "the assumptions reason with the book's numbers (tension positive only while a1 < 8.03 m/s²)",
         m3: *a26, m4: *a26, m5: *a26, R2: *a26, R3: *a26, i2: *a26, i3: *a26}
  "29": {m2: &a29 "the assumptions reason with the book's numbers (net 0.0025 m g on the 15° face)",
         m3: *a29, m4: *a29, alpha: *a29, beta: *a29, f: *a29, delta: *a29}
