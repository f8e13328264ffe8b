# Task 8.3, Table 2 (Figs. 111-113), transcribed from the OCR of the seed
# (/work/shared/seed/section8.md, seed lines 676-718; the table is printed in two parts, rows 1-15
# at lines 684-698 and rows 16-30, 'Continuation of the tab. 2', at lines 704-718). One row per
# variant; the comment above each row is the row as the OCR prints it (cells separated by ' | ', an
# empty cell shown as '·', <i> tags dropped, trailing empty cells cut). Every OCR row has 8 or 9
# cells, aligned with the header
#   variant | linear dimensions | Q | P | M | c | h | determine | notes;
# no cell needed moving.
# Header as printed (seed lines 682-683, 702-703): 'Forces, N' over Q and P; 'Moment of a couple M,
# N · n' = N·m (OCR 'n' for m); 'Stiffness factor c, N/cm'; 'Spring deflection h, cn' = cm.
# OCR readings applied everywhere and not repeated per row (design.md §2.1):
#   '-', '_', '—', empty cell = not given (null); decimal comma '2,5' = 2.5;
#   'Р' (Cyrillic) = P; 'М' (Cyrillic) = M; 'С' (Cyrillic) = c in 'Determine';
#   LaTeX '$OA = 10 \ cm$' = OA = 10 cm; '$O_1 A$' = O1A, '$r_1$' = r1, 'd_1' = d1, 'l_1' = l1;
#   '2 • 10 ³' = 2·10³ = 2000.
# Numbers are exact decimal strings in the header's units: lengths in cm, Q and P in N, M in N·m,
# c in N/cm, h in cm. 'dimensions' holds the lengths the row gives a number for (cm, by the
# book's names); 'relations' holds the lengths the row gives only as a relation, written as an
# expression in the other lengths ("4/5*OA" for 'OC: OA = 4:5'); a reconstruction assumes the
# remaining length and the relation gives the rest. 'spring' is what the notes say about the
# spring (compressed / stretched) or null where they say nothing (the reconstruction chooses and
# prints it). 'neglect_weight' lists the links whose weight the notes say to neglect;
# 'P_is_weight' marks row 18 ('P — weight of the block of the radius r2').
task: "8.3"
source: "Table 2 (Figs. 111-113), OCR of the seed"
units:
  dimensions: "cm"
  Q: "N"
  P: "N"
  M: "N*m"
  c: "N/cm"
  h: "cm"
statement:
  task: "Mechanisms are in a state of equilibrium. Their schemas are shown in Fig. 111-113. The necessary data are given in tab. 2. By making use of virtual work principle determine quantity specified in table 2. Neglect the forces of resistance."
  plane: "Mechanisms are located in a vertical plane for variants 3, 6, 10, 14, 16, 18, 19, 25 and 30, the rest of mechanisms are in a horizontal plane."
vertical: [3, 6, 10, 14, 16, 18, 19, 25, 30]
neglect: [resistance]
determine_kinds:
  P: "force P, N"
  M: "moment of the couple M, N·m"
  Q: "force (weight) Q, N"
  c: "stiffness factor of the spring c, N/cm"
  h: "deflection of the spring h, cm"
rows:
  # seed line 684: 1 | $OA = 10 \ cm$ | _ | _ | 20 | _ | _ | Р
  - variant: 1
    dimensions: {OA: "10"}
    relations: {}
    Q: null
    P: null
    M: "20"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 685: 2 | $O_1 A = 20 \ cm$ | _ | 100 | _ | _ | _ | М
  - variant: 2
    dimensions: {O1A: "20"}
    relations: {}
    Q: null
    P: "100"
    M: null
    c: null
    h: null
    determine: M
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      dimensions: "'$O_1 A$' = O1A"
    doubts: []
  # seed line 686: 3 | $r_1 = 20 \ cm, r_2 = 30 \ cm, r_3 = 40 \ cm$ | _ | _ | 100 | _ | _ | Q
  - variant: 3
    dimensions: {r1: "20", r2: "30", r3: "40"}
    relations: {}
    Q: null
    P: null
    M: "100"
    c: null
    h: null
    determine: Q
    vertical: true
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 687: 4 | OC: OA = 4:5 | - | 200 | _ | _ | 4 | С
  - variant: 4
    dimensions: {}
    relations: {OC: "4/5*OA"}
    Q: null
    P: "200"
    M: null
    c: null
    h: "4"
    determine: c
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      relations: "printed 'OC: OA = 4:5', read as OC = (4/5)·OA"
      determine: "Cyrillic 'С' = c"
    doubts: []
  # seed line 688: 5 | $OA = 100 \ cm$ | _ | — | 10 | _ | _ | Р
  - variant: 5
    dimensions: {OA: "100"}
    relations: {}
    Q: null
    P: null
    M: "10"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 689: 6 | $r_1 = 15 \ cm, r_2 = 50 \ cm,$ $r_3 = 20 \ cm, O_1 A = 80 \ cm$ | 200 | _ | _ | _ | - | Р | Neglect the weight of the handle $O_1 A$
  - variant: 6
    dimensions: {r1: "15", r2: "50", r3: "20", O1A: "80"}
    relations: {}
    Q: "200"
    P: null
    M: null
    c: null
    h: null
    determine: P
    vertical: true
    spring: null
    neglect_weight: ["O1A"]
    P_is_weight: false
    notes: "Neglect the weight of the handle O1A"
    corrections: {}
    doubts: []
  # seed line 690: 7 | OC = OA | _ | _ | _ | 10 | 3 | Р | Spring is compressed
  - variant: 7
    dimensions: {}
    relations: {OC: "OA"}
    Q: null
    P: null
    M: null
    c: "10"
    h: "3"
    determine: P
    vertical: false
    spring: compressed
    neglect_weight: []
    P_is_weight: false
    notes: "Spring is compressed"
    corrections: {}
    doubts: []
  # seed line 691: 8 | OC = AC | — | 200 | _ | 10 | 2 | Q | The same
  - variant: 8
    dimensions: {}
    relations: {OC: "AC"}
    Q: null
    P: "200"
    M: null
    c: "10"
    h: "2"
    determine: Q
    vertical: false
    spring: compressed
    neglect_weight: []
    P_is_weight: false
    notes: "The same"
    corrections:
      notes: "'The same' repeats row 7's note: the spring is compressed"
    doubts: []
  # seed line 692: 9 | $OA = 20 \ cm$ | 200 | _ | — | _ | _ | М
  - variant: 9
    dimensions: {OA: "20"}
    relations: {}
    Q: "200"
    P: null
    M: null
    c: null
    h: null
    determine: M
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 693: 10 | $r_1 = 15 \ cm, r_2 = 40 \ cm,$ $r_3 = 20 \ cm, OA$ $= 100 \ cm$ | 2 • 10 ³ | _ | _ | _ | 4 | С | Neglect the weight of the handle OA
  - variant: 10
    dimensions: {r1: "15", r2: "40", r3: "20", OA: "100"}
    relations: {}
    Q: "2000"
    P: null
    M: null
    c: null
    h: "4"
    determine: c
    vertical: true
    spring: null
    neglect_weight: ["OA"]
    P_is_weight: false
    notes: "Neglect the weight of the handle OA"
    corrections:
      Q: "printed '2 • 10 ³' = 2·10³ = 2000"
    doubts: []
  # seed line 694: 11 | $OA = 20 \ cm$ | — | — | 300 | — | _ | Р
  - variant: 11
    dimensions: {OA: "20"}
    relations: {}
    Q: null
    P: null
    M: "300"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 695: 12 | $0_1 D = 60 \ cm, 0A = 20 \ cm$ | _ | _ | 100 | _ | — | Р
  - variant: 12
    dimensions: {O1D: "60", OA: "20"}
    relations: {}
    Q: null
    P: null
    M: "100"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      dimensions: "printed '0_1 D = 60 cm, 0A = 20 cm': the digit 0 is the letter O (O1D, OA)"
    doubts: []
  # seed line 696: 13 | $OA = 40 \ cm$ | — | _ | 200 | — | — | Р
  - variant: 13
    dimensions: {OA: "40"}
    relations: {}
    Q: null
    P: null
    M: "200"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 697: 14 | $OB = 2 \cdot OA$ | 20 | _ | _ | 25 | 3 | Р | Neglect the weight of OA and OB ; spring is stretched
  - variant: 14
    dimensions: {}
    relations: {OB: "2*OA"}
    Q: "20"
    P: null
    M: null
    c: "25"
    h: "3"
    determine: P
    vertical: true
    spring: stretched
    neglect_weight: ["OA", "OB"]
    P_is_weight: false
    notes: "Neglect the weight of OA and OB; spring is stretched"
    corrections: {}
    doubts: []
  # seed line 698: 15 | AC = OC = OD | 3 • 10 ³ | _ | _ | 250 | 3 | Р | Spring is compressed
  - variant: 15
    dimensions: {}
    relations: {OC: "AC", OD: "AC"}
    Q: "3000"
    P: null
    M: null
    c: "250"
    h: "3"
    determine: P
    vertical: false
    spring: compressed
    neglect_weight: []
    P_is_weight: false
    notes: "Spring is compressed"
    corrections:
      relations: "printed 'AC = OC = OD': OC and OD are written in terms of AC"
      Q: "printed '3 • 10 ³' = 3000"
    doubts: []
  # seed line 704: 16 | $d_1 = 80 \ cm, d_2 = 25 \ cm, l_1 = 100 \ cm, l_2 = 50 \ cm$ | 5 • 10 ³ | _ | _ | 100 | 4 | P | Neglect the weight of O_1A and O_2B . Spring is compressed
  - variant: 16
    dimensions: {d1: "80", d2: "25", l1: "100", l2: "50"}
    relations: {}
    Q: "5000"
    P: null
    M: null
    c: "100"
    h: "4"
    determine: P
    vertical: true
    spring: compressed
    neglect_weight: ["O1A", "O2B"]
    P_is_weight: false
    notes: "Neglect the weight of O1A and O2B. Spring is compressed"
    corrections:
      Q: "printed '5 • 10 ³' = 5000"
    doubts: []
  # seed line 705: 17 | $OA = 20 \ cm$ | _ | _ | 200 | _ | _ | Р
  - variant: 17
    dimensions: {OA: "20"}
    relations: {}
    Q: null
    P: null
    M: "200"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 706: 18 | $r_1 = 20 \ cm,$ $r_2 = 30 \ cm$ | 200 | 200 | _ | 100 | · | h | P — weight of the block of the radius r_2
  - variant: 18
    dimensions: {r1: "20", r2: "30"}
    relations: {}
    Q: "200"
    P: "200"
    M: null
    c: "100"
    h: null
    determine: h
    vertical: true
    spring: null
    neglect_weight: []
    P_is_weight: true
    notes: "P — weight of the block of the radius r2"
    corrections:
      h: "the h cell is empty: h is what is determined"
    doubts: []
  # seed line 707: 19 | $r_1 = 20 \ cm,$ $r_2 = 30 \ cm, OA = 25 \ cm$ | _ | _ | 100 | _ | _ | Р | Neglect the weight of the link AB
  - variant: 19
    dimensions: {r1: "20", r2: "30", OA: "25"}
    relations: {}
    Q: null
    P: null
    M: "100"
    c: null
    h: null
    determine: P
    vertical: true
    spring: null
    neglect_weight: ["AB"]
    P_is_weight: false
    notes: "Neglect the weight of the link AB"
    corrections: {}
    doubts: []
  # seed line 708: 20 | $OA = AB = AC = 50 \ cm$ | 50 | 100 | — | _ | - | М
  - variant: 20
    dimensions: {OA: "50", AB: "50", AC: "50"}
    relations: {}
    Q: "50"
    P: "100"
    M: null
    c: null
    h: null
    determine: M
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      dimensions: "printed 'OA = AB = AC = 50 cm': each length is 50 cm"
    doubts: []
  # seed line 709: 21 | OA = AB = AC = DC = = 25 cm | _ | 200 | _ | _ | _ | М
  - variant: 21
    dimensions: {OA: "25", AB: "25", AC: "25", DC: "25"}
    relations: {}
    Q: null
    P: "200"
    M: null
    c: null
    h: null
    determine: M
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      dimensions: "printed 'OA = AB = AC = DC = = 25 cm' (a doubled '='): each length is 25 cm"
    doubts: []
  # seed line 710: 22 | $OA = 40 \ cm$ | _ | _ | 400 | - | _ | Р
  - variant: 22
    dimensions: {OA: "40"}
    relations: {}
    Q: null
    P: null
    M: "400"
    c: null
    h: null
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # seed line 711: 23 | $OC = 2OA = 100 \ cm$ | _ | 200 | 50 | 50 | _ | h
  - variant: 23
    dimensions: {OC: "100", OA: "50"}
    relations: {}
    Q: null
    P: "200"
    M: "50"
    c: "50"
    h: null
    determine: h
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      dimensions: "printed 'OC = 2OA = 100 cm': OC = 100 cm, OA = 50 cm"
    doubts: []
  # seed line 712: 24 | AD = OD = OBcm | _ | 250 | _ | 150 | 2,5 | Q | Spring is compressed
  - variant: 24
    dimensions: {}
    relations: {AD: "OB", OD: "OB"}
    Q: null
    P: "250"
    M: null
    c: "150"
    h: "2.5"
    determine: Q
    vertical: false
    spring: compressed
    neglect_weight: []
    P_is_weight: false
    notes: "Spring is compressed"
    corrections:
      relations: "printed 'AD = OD = OBcm': AD and OD are written in terms of OB"
      h: "decimal comma '2,5' = 2.5"
    doubts:
      - "the length of OB is lost in the OCR ('OBcm': the number before 'cm' is missing); a reconstruction must assume it and check that the answer does not depend on it, or say that it does"
  # seed line 713: 25 | OD = DB = 0,8AO | 400 | _ | · | 120 | 3 | Р | Neglect the weight of AO and BO. Spring is stretched
  - variant: 25
    dimensions: {}
    relations: {OD: "4/5*AO", DB: "4/5*AO"}
    Q: "400"
    P: null
    M: null
    c: "120"
    h: "3"
    determine: P
    vertical: true
    spring: stretched
    neglect_weight: ["AO", "BO"]
    P_is_weight: false
    notes: "Neglect the weight of AO and BO. Spring is stretched"
    corrections:
      relations: "printed 'OD = DB = 0,8AO' (decimal comma): OD = DB = 0.8·AO = (4/5)·AO"
    doubts: []
  # seed line 714: 26 | OA = 25cm | _ | 500 | 120 | _ | 2 | С | Spring is stretched
  - variant: 26
    dimensions: {OA: "25"}
    relations: {}
    Q: null
    P: "500"
    M: "120"
    c: null
    h: "2"
    determine: c
    vertical: false
    spring: stretched
    neglect_weight: []
    P_is_weight: false
    notes: "Spring is stretched"
    corrections: {}
    doubts: []
  # seed line 715: 27 | OB = AB | _ | · | _ | 180 | 2 | Р
  - variant: 27
    dimensions: {}
    relations: {AB: "OB"}
    Q: null
    P: null
    M: null
    c: "180"
    h: "2"
    determine: P
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      P: "the P cell is empty (not '_'): P is what is determined"
    doubts: []
  # seed line 716: 28 | OB = (5/4)OA | _ | 450 | _ | - | _ | Q
  - variant: 28
    dimensions: {}
    relations: {OB: "5/4*OA"}
    Q: null
    P: "450"
    M: null
    c: null
    h: null
    determine: Q
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      relations: "printed 'OB = (5/4)OA'"
    doubts: []
  # seed line 717: 29 | $AO = 30 \ cm, BD = O_1D$ | _ | - | 120 | 100 | _ | h
  - variant: 29
    dimensions: {AO: "30"}
    relations: {BD: "O1D"}
    Q: null
    P: null
    M: "120"
    c: "100"
    h: null
    determine: h
    vertical: false
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections:
      dimensions: "printed 'AO = 30 cm, BD = O1D' ('O_1D')"
    doubts: []
  # seed line 718: 30 | $ \begin{array}{l} r_1 = 15 cm, r_2 = 36 \ cm, \\ r_3 = 10 \ cm, r_4 = 20 \ cm \end{array} $ | _ | 600 | · | _ | _ | Q
  - variant: 30
    dimensions: {r1: "15", r2: "36", r3: "10", r4: "20"}
    relations: {}
    Q: null
    P: "600"
    M: null
    c: null
    h: null
    determine: Q
    vertical: true
    spring: null
    neglect_weight: []
    P_is_weight: false
    notes: null
    corrections: {}
    doubts: []
  # worked example of 8.3 (seed lines 535-540, Fig. 109): 'Q = 100 N; c = 5 N/cm; r_1 = 20 cm;
  # r_2 = 40 cm; r_3 = 10 cm; OA = l = 50 cm; α = 30°; β = 90°'; 'Determine deformation of the
  # spring h in a state of equilibrium neglecting the weight of the links OA and AB.'
  - variant: "example"
    dimensions: {r1: "20", r2: "40", r3: "10", l: "50"}
    relations: {}
    angles: {alpha: "30", beta: "90"}
    Q: "100"
    P: null
    M: null
    c: "5"
    h: null
    determine: h
    vertical: true
    spring: compressed
    neglect_weight: ["OA", "AB"]
    P_is_weight: false
    notes: "Neglect the weight of the links OA and AB"
    corrections:
      l: "the example writes 'OA = l = 50 cm'; the length is stored as l (the book's symbol in its formulas)"
      spring: "the solution ends 'Consequently the spring is compressed on 1,74 cm'"
    doubts:
      - "the printed h = 1,74 cm does not follow from the book's own formula: Q r1 r3 cos 30° / (c r2 l) = 100·0.2·0.1·0.866 / (500·0.4·0.5) m = 1.732 cm (a slip in the last digit); the givens are unaffected"
      - "the figure is lost: α = 30° is read as the angle between the rod AB and the guide of the slider B and β = 90° as the angle OAB (the only reading that gives the book's PB/PA = 1/cos 30° from triangle APB)"
