# Task 8.2, Table 1 (Figs. 106-108), transcribed from the OCR of the seed
# (/work/shared/seed/section8.md, seed lines 482-527). One row per variant; the comment above each
# row is the row as the OCR prints it (cells separated by ' | ', an empty cell shown as '·',
# <i> tags dropped), which is the evidence the corrections refer to.
#
# Columns (14 cells + notes in every OCR row, so the cells are aligned by count even where the
# header is garbled): m1 m2 m3 m4 R2 R3 i2 i3 α β f δ s Notes.
# OCR readings applied everywhere and not repeated per row (design.md §2.1):
#   'т' (Cyrillic) = m;  'I', '_', '—', '-', empty cell = not given (null);
#   decimal comma '0,10' = 0.10;  '0,1π' = "0.1*pi";  '<i>m</i>' markup dropped.
# Masses are multiples of m = m1 as exact fractions in strings ("1/5" = m/5).
# Every row was checked against the statement's friction lists: f is printed exactly in the
# sliding-friction variants and δ exactly in the rolling-friction variants (no mismatch).
task: "8.2"
source: "Table 1 (Figs. 106-108), OCR of the seed"
units:
  m: "multiples of m (= m_1)"
  R: "cm"
  i: "cm"
  angles: "deg"
  delta: "cm"
  s: "m"
statement:
  sliding_friction: "variants 1-3, 5, 6, 8-12, 17—23, 28-30"
  rolling_friction_body_3: "variants 2, 4, 6-9, 11, 13-15, 20, 21, 24, 27, 29"
sliding_friction_variants: [1, 2, 3, 5, 6, 8, 9, 10, 11, 12, 17, 18, 19, 20, 21, 22, 23, 28, 29, 30]
rolling_friction_variants: [2, 4, 6, 7, 8, 9, 11, 13, 14, 15, 20, 21, 24, 27, 29]
rows:
  # seed line 489: 1 | т | 4m | 1/5m | 4/3 m | - | — | — | · | — | 60 | 0,10 | _ | 2
  - variant: 1
    m1: "1"
    m2: "4"
    m3: "1/5"
    m4: "4/3"
    R2: null
    R3: null
    i2: null
    i3: null
    alpha: null
    beta: 60
    f: "0.10"
    delta: null
    s: "2"
    notes: null
    corrections: {}
    doubts: []
  # seed line 490: 2 | т | 1/2m | 1/3m | _ | I | 30 | — | 20 | 30 | 45 | 0,22 | 0,20 | 2
  - variant: 2
    m1: "1"
    m2: "1/2"
    m3: "1/3"
    m4: null
    R2: null
    R3: 30
    i2: null
    i3: 20
    alpha: 30
    beta: 45
    f: "0.22"
    delta: "0.20"
    s: "2"
    notes: null
    corrections: {}
    doubts: []
  # seed line 491: 3 | т | т | 1/10m | т | · | — | — | - | 45 | Ι | 0,10 | _ | 2
  - variant: 3
    m1: "1"
    m2: "1"
    m3: "1/10"
    m4: "1"
    R2: null
    R3: null
    i2: null
    i3: null
    alpha: 45
    beta: null
    f: "0.10"
    delta: null
    s: "2"
    notes: null
    corrections:
      beta: "printed 'Ι' (Greek capital iota, U+0399), an OCR form of the 'not given' dash"
    doubts: []
  # seed line 492: 4 | m | 2m | 40 m | m | 20 | 40 | 18 | · | _ | _ | _ | 0,30 | 0,1π | Neglect the masses of the slider B , links AB and BC
  - variant: 4
    m1: "1"
    m2: "2"
    m3: "40"
    m4: "1"
    R2: 20
    R3: 40
    i2: 18
    i3: null
    alpha: null
    beta: null
    f: null
    delta: "0.30"
    s: "0.1*pi"
    notes: "Neglect the masses of the slider B, links AB and BC"
    corrections: {}
    doubts: []
  # seed line 493: 5 | т | 2m | m | _ | 20 | 15 | 18 | _ | 60 | _ | 0,12 | _ | 0.28π | Neglect the mass of the cage
  - variant: 5
    m1: "1"
    m2: "2"
    m3: "1"
    m4: null
    R2: 20
    R3: 15
    i2: 18
    i3: null
    alpha: 60
    beta: null
    f: "0.12"
    delta: null
    s: "0.28*pi"
    notes: "Neglect the mass of the cage"
    corrections:
      s: "printed '0.28π' with a decimal point instead of the comma used elsewhere; same value 0.28π m"
    doubts: []
  # seed line 494: 6 | т | 3 m | m | — | - | 28 | — | · | 30 | 45 | 0,10 | 0,28 | 1,5
  - variant: 6
    m1: "1"
    m2: "3"
    m3: "1"
    m4: null
    R2: null
    R3: 28
    i2: null
    i3: null
    alpha: 30
    beta: 45
    f: "0.10"
    delta: "0.28"
    s: "1.5"
    notes: null
    corrections: {}
    doubts: []
  # seed line 495: 7 | т | 2 m | 2 m | — | 16 | 25 | 14 | · | 30 | · | — | 0,20 | 2
  - variant: 7
    m1: "1"
    m2: "2"
    m3: "2"
    m4: null
    R2: 16
    R3: 25
    i2: 14
    i3: null
    alpha: 30
    beta: null
    f: null
    delta: "0.20"
    s: "2"
    notes: null
    corrections: {}
    doubts: []
  # seed line 496: 8 | т | 1/2m | 1/3m | — | - | 30 | — | · | 30 | 45 | 0,15 | 0,20 | 1,75
  - variant: 8
    m1: "1"
    m2: "1/2"
    m3: "1/3"
    m4: null
    R2: null
    R3: 30
    i2: null
    i3: null
    alpha: 30
    beta: 45
    f: "0.15"
    delta: "0.20"
    s: "1.75"
    notes: null
    corrections: {}
    doubts: []
  # seed line 497: 9 | т | 2 m | 9m | _ | I | 30 | — | 20 | 30 | I | 0,12 | 0,25 | 1,5
  - variant: 9
    m1: "1"
    m2: "2"
    m3: "9"
    m4: null
    R2: null
    R3: 30
    i2: null
    i3: 20
    alpha: 30
    beta: null
    f: "0.12"
    delta: "0.25"
    s: "1.5"
    notes: null
    corrections: {}
    doubts:
      - column: "m3"
        text: "printed '9m' cleanly and kept; it is large next to rows 2, 8, 11 of similar layout (m3 = 1/3m, 1/3m, 1/4m), so a lost '1/' (1/9m) is conceivable but nothing in the OCR supports it; check against the printed book."
  # seed line 498: 10 | т | 1/4m | 1/4m | 1/5 m | - | _ | — | _ | 60 | 1 | 0,10 | - | 3
  - variant: 10
    m1: "1"
    m2: "1/4"
    m3: "1/4"
    m4: "1/5"
    R2: null
    R3: null
    i2: null
    i3: null
    alpha: 60
    beta: null
    f: "0.10"
    delta: null
    s: "3"
    notes: null
    corrections:
      beta: "printed '1': an OCR form of 'I'/'—' (not given); an angle of 1° is not one of the table's angles (15/30/45/60)"
    doubts: []
  # seed line 499: 11 | т | 1/2m | 1/4m | _ | - | 30 | — | 25 | 30 | 45 | 0,17 | 0,20 | 2,5
  - variant: 11
    m1: "1"
    m2: "1/2"
    m3: "1/4"
    m4: null
    R2: null
    R3: 30
    i2: null
    i3: 25
    alpha: 30
    beta: 45
    f: "0.17"
    delta: "0.20"
    s: "2.5"
    notes: null
    corrections: {}
    doubts: []
  # seed line 500: 12 | т | 1/2 m | 1/5m | т | 30 | - | 20 | - | 30 | _ | 0,20 | _ | 2,5
  - variant: 12
    m1: "1"
    m2: "1/2"
    m3: "1/5"
    m4: "1"
    R2: 30
    R3: null
    i2: 20
    i3: null
    alpha: 30
    beta: null
    f: "0.20"
    delta: null
    s: "2.5"
    notes: null
    corrections: {}
    doubts: []
  # seed line 501: 13 | т | 2 m | 5 m | 2 m | 30 | 20 | 26 | _ | 30 | _ | — | 0,24 | 2
  - variant: 13
    m1: "1"
    m2: "2"
    m3: "5"
    m4: "2"
    R2: 30
    R3: 20
    i2: 26
    i3: null
    alpha: 30
    beta: null
    f: null
    delta: "0.24"
    s: "2"
    notes: null
    corrections: {}
    doubts: []
  # seed line 502: 14 | m | 1/2m | 5 m | 4 m | _ | 25 | _ | _ | _ | _ | _ | 0,20 | 2 | The masses of all the wheels are equal
  - variant: 14
    m1: "1"
    m2: "1/2"
    m3: "5"
    m4: "4"
    R2: null
    R3: 25
    i2: null
    i3: null
    alpha: null
    beta: null
    f: null
    delta: "0.20"
    s: "2"
    notes: "The masses of all the wheels are equal"
    corrections: {}
    doubts: []
  # seed line 503: 15 | m | 1/2m | 4 m | 1/2m | 20 | 15 | 18 | — | 60 | _ | — | 0,25 | 1,5
  - variant: 15
    m1: "1"
    m2: "1/2"
    m3: "4"
    m4: "1/2"
    R2: 20
    R3: 15
    i2: 18
    i3: null
    alpha: 60
    beta: null
    f: null
    delta: "0.25"
    s: "1.5"
    notes: null
    corrections: {}
    doubts: []
  # seed line 511: 16 | т | 1/10m | 1/20m | 1/10m | 10 | 12 | - | _ | - | _ | _ | _ | 0,05π | Neglect the mass of the cage
  - variant: 16
    m1: "1"
    m2: "1/10"
    m3: "1/20"
    m4: "1/10"
    R2: 10
    R3: 12
    i2: null
    i3: null
    alpha: null
    beta: null
    f: null
    delta: null
    s: "0.05*pi"
    notes: "Neglect the mass of the cage"
    corrections: {}
    doubts: []
  # seed line 512: 17 | m | 1/4 m | 1/5m | 1/10m | 20 | _ | 15 | - | 60 | _ | 0,10 | _ | 0,16π | Consider connecting rod 3 as a thin homogeneous rod
  - variant: 17
    m1: "1"
    m2: "1/4"
    m3: "1/5"
    m4: "1/10"
    R2: 20
    R3: null
    i2: 15
    i3: null
    alpha: 60
    beta: null
    f: "0.10"
    delta: null
    s: "0.16*pi"
    notes: "Consider connecting rod 3 as a thin homogeneous rod"
    corrections: {}
    doubts: []
  # OCR copy A, seed line 513 (chosen for m2, R2, i2, alpha): 10 | 200 | 2m | ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~ | · | 25 | 15 | 22 | · | 60 | · | 015 | · | 0.2 - | Naglaat the mass of the enge
  # OCR copy B, seed line 514 (chosen for m1, m3): 10 | m | 5111 | III | · | 55 | 15 | 32 | _ | 00 | _ | 0,15 | · | 0,211 | Neglect the mass of the cage
  - variant: 18
    m1: "1"
    m2: "2"
    m3: "1"
    m4: null
    R2: 25
    R3: 15
    i2: 22
    i3: null
    alpha: 60
    beta: null
    f: "0.15"
    delta: null
    s: "0.2*pi"
    notes: "Neglect the mass of the cage"
    corrections:
      variant: "both OCR copies (seed lines 513 and 514) print '10'; they sit between rows 17 and 19 and row 10 is already printed at line 498, so this is row 18 ('8' read as '0')"
      row: "two OCR copies of one row; each cell is taken from the copy that reads it legibly, and where both are legible and differ (m2, R2, i2) copy A is chosen: see doubts"
      m1: "copy B prints 'm' (copy A: '200', garbage)"
      m2: "copy A prints '2m' (clean); copy B prints '5111', read before as 5m ('5' + 'm' in three strokes)"
      m3: "copy B prints 'III' (italic m broken into three strokes) = m; copy A is illegible ('~~~~')"
      R2: "copy A prints '25'; copy B prints '55'"
      i2: "copy A prints '22'; copy B prints '32'"
      alpha: "copy A prints '60'; copy B prints '00' (not an angle)"
      f: "copy B prints '0,15'; copy A '015' (comma lost); both 0.15"
      s: "copy B prints '0,211', copy A '0.2 -': 0,2π with π rendered as '11' in B and lost (' -') in A; s = 0.211 m would be the only 3-decimal s in the table"
    doubts:
      - column: "row"
        text: >-
          Row 18 exists twice in the OCR, conflicting in m2 (2m / 5m), R2 (25 / 55 cm) and i2 (22 /
          32 cm). Re-weighed (this choice replaces an earlier one of copy B): (1) the digits alone
          are a tie, either reading needs three misread digits in the other copy, and which line's
          words are cleaner ('Neglect the mass of the cage' vs 'Naglaat ...') says nothing about
          its digits: copy B also garbles α ('00') and m2 ('5111'), while copy A's m2, R2, R3, i2,
          α cells are all clean; (2) the table: R2 = 55 cm would be by far its largest radius
          (every other row gives 10-30 cm), and i2/R2 = 32/55 = 0.58 would lie below every other
          row that gives both (0.67-0.90), while copy A's 22/25 = 0.88 lies inside; (3) the
          mechanism: with copy B's numbers the only planetary gear that turns the cage a definite
          angle makes wheel 2 a 55 cm internal ring gear, whose radius of gyration cannot be 0.58 R2
          (the material of a ring gear lies at or outside R/√2 = 38.9 cm); copy A makes wheel 2 a
          sun with an ordinary i2 = 0.88 R2 in a fixed ring of R2 + 2 R3 = 55 cm; (4) row 5, the
          other 'Neglect the mass of the cage' row with α = 60° and R3 = 15 cm, reads m | 2m | m |
          R2 = 20 | R3 = 15 | i2 = 18: copy A (m2 = 2m, i2/R2 = 0.88 against row 5's 0.90) is the same
          design, scaled. Copy A is chosen; m1 and m3 come from copy B (copy A's are illegible).
          Copy B's reading gives v1 = 1.559 m/s, a1 = 1.399 m/s² (2.4 % and 4.7 % below); check
          against the printed book.
      - column: "m2"
        text: "2m (copy A) vs 5m (copy B, '5111'). A third reading, 3m with R2 = 35 cm, would explain both copies by misreads of '3'; it is not taken (copy A needs no misread at all)."
      - column: "R2"
        text: "25 cm (copy A) vs 55 cm (copy B); 55 cm would be the table's largest radius by far (others 10-30 cm)."
      - column: "i2"
        text: "22 cm (copy A, i2/R2 = 0.88) vs 32 cm (copy B, i2/R2 = 0.58, below every other row's 0.67-0.90)."
  # seed line 515: 19 | m | 1/3m | 1/10m | m | 24 | — | 20 | · | 60 | · | 0,15 | — | 1,5
  - variant: 19
    m1: "1"
    m2: "1/3"
    m3: "1/10"
    m4: "1"
    R2: 24
    R3: null
    i2: 20
    i3: null
    alpha: 60
    beta: null
    f: "0.15"
    delta: null
    s: "1.5"
    notes: null
    corrections: {}
    doubts: []
  # seed line 516: 20 | m | 2 m | 20m | — | 20 | 15 | 16 | — | 30 | · | 0,10 | 0,20 | 0,2π | Neglect the masses of the slider
  - variant: 20
    m1: "1"
    m2: "2"
    m3: "20"
    m4: null
    R2: 20
    R3: 15
    i2: 16
    i3: null
    alpha: 30
    beta: null
    f: "0.10"
    delta: "0.20"
    s: "0.2*pi"
    notes: "Neglect the masses of the slider B, links AB and BC"
    corrections:
      notes: "the note is split over two OCR lines (seed lines 516-517); joined"
    doubts: []
  # seed line 518: 21 | т | m | 2 m | _ | 20 | 20 | 16 | · | 30 | 45 | 0,20 | 0,32 | 1,2
  - variant: 21
    m1: "1"
    m2: "1"
    m3: "2"
    m4: null
    R2: 20
    R3: 20
    i2: 16
    i3: null
    alpha: 30
    beta: 45
    f: "0.20"
    delta: "0.32"
    s: "1.2"
    notes: null
    corrections: {}
    doubts: []
  # seed line 519: 22 | т | 1/2 m | 1/4m | _ | 20 | 10 | _ | · | 60 | — | 0,17 | · | 0,1π | Neglect the mass of the cage
  - variant: 22
    m1: "1"
    m2: "1/2"
    m3: "1/4"
    m4: null
    R2: 20
    R3: 10
    i2: null
    i3: null
    alpha: 60
    beta: null
    f: "0.17"
    delta: null
    s: "0.1*pi"
    notes: "Neglect the mass of the cage"
    corrections: {}
    doubts: []
  # seed line 520: 23 | т | m | 1/10m | 4/5m | 20 | _ | 18 | _ | 30 | _ | 0,10 | _ | 1
  - variant: 23
    m1: "1"
    m2: "1"
    m3: "1/10"
    m4: "4/5"
    R2: 20
    R3: null
    i2: 18
    i3: null
    alpha: 30
    beta: null
    f: "0.10"
    delta: null
    s: "1"
    notes: null
    corrections: {}
    doubts: []
  # seed line 521: 24 | m | 3 m | 20m | _ | 20 | 30 | 18 | _ | — | — | _ | 0,60 | 0,08π | Neglect the masses of the slider B , links AB and BC
  - variant: 24
    m1: "1"
    m2: "3"
    m3: "20"
    m4: null
    R2: 20
    R3: 30
    i2: 18
    i3: null
    alpha: null
    beta: null
    f: null
    delta: "0.60"
    s: "0.08*pi"
    notes: "Neglect the masses of the slider B, links AB and BC"
    corrections: {}
    doubts: []
  # seed line 522: 25 | т | 1/3m | 1/4m | - | 16 | 20 | - | _ | - | - | - | _ | 0,04π | Neglect the mass of the cage
  - variant: 25
    m1: "1"
    m2: "1/3"
    m3: "1/4"
    m4: null
    R2: 16
    R3: 20
    i2: null
    i3: null
    alpha: null
    beta: null
    f: null
    delta: null
    s: "0.04*pi"
    notes: "Neglect the mass of the cage"
    corrections: {}
    doubts: []
  # seed line 523: 26 | m | 1/2m | m | 1/3m | 30 | _ | 20 | · | _ | _ | _ | _ | 0,6π | The masses and moments of inertia of pulleys 2 and 5 are equal. Consider connecting rod 3 as a thin homogeneous rod
  - variant: 26
    m1: "1"
    m2: "1/2"
    m3: "1"
    m4: "1/3"
    R2: 30
    R3: null
    i2: 20
    i3: null
    alpha: null
    beta: null
    f: null
    delta: null
    s: "0.6*pi"
    notes: "The masses and moments of inertia of pulleys 2 and 5 are equal. Consider connecting rod 3 as a thin homogeneous rod"
    corrections: {}
    doubts: []
  # seed line 524: 27 | т | m | 6 m | 1/2m | 20 | 20 | 16 | _ | 30 | _ | _ | 0,20 | 2
  - variant: 27
    m1: "1"
    m2: "1"
    m3: "6"
    m4: "1/2"
    R2: 20
    R3: 20
    i2: 16
    i3: null
    alpha: 30
    beta: null
    f: null
    delta: "0.20"
    s: "2"
    notes: null
    corrections: {}
    doubts: []
  # seed line 525: 28 | m | 2m | 3 m | _ | 20 | _ | 14 | _ | 60 | _ | 0,10 | _ | 0,1π | Consider connecting rod 3 as a thin homogeneous rod
  - variant: 28
    m1: "1"
    m2: "2"
    m3: "3"
    m4: null
    R2: 20
    R3: null
    i2: 14
    i3: null
    alpha: 60
    beta: null
    f: "0.10"
    delta: null
    s: "0.1*pi"
    notes: "Consider connecting rod 3 as a thin homogeneous rod"
    corrections: {}
    doubts: []
  # seed line 526: 29 | т | 1/4m | 1/8m | _ | _ | 35 | — | — | 15 | 30 | 0,20 | 0,20 | 2,4
  - variant: 29
    m1: "1"
    m2: "1/4"
    m3: "1/8"
    m4: null
    R2: null
    R3: 35
    i2: null
    i3: null
    alpha: 15
    beta: 30
    f: "0.20"
    delta: "0.20"
    s: "2.4"
    notes: null
    corrections: {}
    doubts: []
  # seed line 527: 30 | т | 1/2m | 3/10m | 3/2m | 26 | 20 | 20 | 18 | 30 | - 1 | 0,12 | — | 2
  - variant: 30
    m1: "1"
    m2: "1/2"
    m3: "3/10"
    m4: "3/2"
    R2: 26
    R3: 20
    i2: 20
    i3: 18
    alpha: 30
    beta: null
    f: "0.12"
    delta: null
    s: "2"
    notes: null
    corrections:
      beta: "printed '- 1': the dash plus a stray stroke; not given"
    doubts: []
  # worked example of 8.2 (seed lines 232-234)
  - variant: "example"
    m1: "1"
    m2: "2"
    m3: "1"
    m4: "1/2"
    m5: "20"
    R2: 12
    R3: 12
    r2: 6
    r3: 9
    R5: 20
    l: 48
    i2: 8
    i3: 10
    alpha: 30
    beta: null
    f: "0.1"
    delta: "0.2"
    s: "0.06*pi"
    notes: "Fig. 105a. r2 = 0.5R2 (= 6 cm), r3 = 0.75R3 (= 9 cm), AB = l = 4R3 (= 48 cm). Neglect rolling friction of a body 2, masses of the link BC_5 and the slide B. Connecting rod 4 is a thin homogeneous rod. Roller 5 is a homogeneous solid cylinder. f acts on weight 1; δ is the rolling friction of roller 5 (not of body 3). Book's answer: v1 = 0,21 m/s, a1 = 0,115 m/s²."
    corrections:
      m1: "printed 'm_1 is a mass of the weight l': 'l' is the digit 1"
      i3: "printed 'i_3 , = 10 cm': stray comma"
      r2: "given as r2 = 0.5R2; stored in cm"
      r3: "given as r3 = 0.75R3; stored in cm"
      l: "given as AB = l = 4R3; stored in cm"
      m4: "given as 0.5m1; stored as the fraction 1/2"
    doubts: []
