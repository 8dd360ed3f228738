# outcome: derived
coordinates: [a, b]
definitions:
  s0: a
  s1: s0 + sin(a + 1*b)/1
  s2: s1 + sin(a + 2*b)/2
  s3: s2 + sin(a + 3*b)/3
  s4: s3 + sin(a + 4*b)/4
  s5: s4 + sin(a + 5*b)/5
  s6: s5 + sin(a + 6*b)/6
  s7: s6 + sin(a + 7*b)/7
  s8: s7 + sin(a + 8*b)/8
  s9: s8 + sin(a + 9*b)/9
  s10: s9 + sin(a + 10*b)/10
  s11: s10 + sin(a + 11*b)/11
  s12: s11 + sin(a + 12*b)/12
  s13: s12 + sin(a + 13*b)/13
  s14: s13 + sin(a + 14*b)/14
  s15: s14 + sin(a + 15*b)/15
  s16: s15 + sin(a + 16*b)/16
  s17: s16 + sin(a + 17*b)/17
  s18: s17 + sin(a + 18*b)/18
  s19: s18 + sin(a + 19*b)/19
  s20: s19 + sin(a + 20*b)/20
  s21: s20 + sin(a + 21*b)/21
  s22: s21 + sin(a + 22*b)/22
  s23: s22 + sin(a + 23*b)/23
  s24: s23 + sin(a + 24*b)/24
  s25: s24 + sin(a + 25*b)/25
  s26: s25 + sin(a + 26*b)/26
  s27: s26 + sin(a + 27*b)/27
  s28: s27 + sin(a + 28*b)/28
  s29: s28 + sin(a + 29*b)/29
  s30: s29 + sin(a + 30*b)/30
  s31: s30 + sin(a + 31*b)/31
  s32: s31 + sin(a + 32*b)/32
  s33: s32 + sin(a + 33*b)/33
  s34: s33 + sin(a + 34*b)/34
  s35: s34 + sin(a + 35*b)/35
  s36: s35 + sin(a + 36*b)/36
  s37: s36 + sin(a + 37*b)/37
  s38: s37 + sin(a + 38*b)/38
  s39: s38 + sin(a + 39*b)/39
  s40: s39 + sin(a + 40*b)/40
particles: {p: {mass: 1, position: [s40, b]}}
potential: s40**2
initial: {a: 0.1, b: 0.2}
