# outcome: refused :292:35: error: position of 'bob_44' needs more than 1,000,000 term products to expand
name: chain_60
title: Planar 60-link pendulum
coordinates: [theta_1, theta_2, theta_3, theta_4, theta_5, theta_6, theta_7, theta_8, theta_9, theta_10, theta_11, theta_12, theta_13, theta_14, theta_15, theta_16, theta_17, theta_18, theta_19, theta_20, theta_21, theta_22, theta_23, theta_24, theta_25, theta_26, theta_27, theta_28, theta_29, theta_30, theta_31, theta_32, theta_33, theta_34, theta_35, theta_36, theta_37, theta_38, theta_39, theta_40, theta_41, theta_42, theta_43, theta_44, theta_45, theta_46, theta_47, theta_48, theta_49, theta_50, theta_51, theta_52, theta_53, theta_54, theta_55, theta_56, theta_57, theta_58, theta_59, theta_60]
parameters:
  g: 9.81
  m_1: 1.0
  l_1: 1.0
  m_2: 1.0
  l_2: 1.0
  m_3: 1.0
  l_3: 1.0
  m_4: 1.0
  l_4: 1.0
  m_5: 1.0
  l_5: 1.0
  m_6: 1.0
  l_6: 1.0
  m_7: 1.0
  l_7: 1.0
  m_8: 1.0
  l_8: 1.0
  m_9: 1.0
  l_9: 1.0
  m_10: 1.0
  l_10: 1.0
  m_11: 1.0
  l_11: 1.0
  m_12: 1.0
  l_12: 1.0
  m_13: 1.0
  l_13: 1.0
  m_14: 1.0
  l_14: 1.0
  m_15: 1.0
  l_15: 1.0
  m_16: 1.0
  l_16: 1.0
  m_17: 1.0
  l_17: 1.0
  m_18: 1.0
  l_18: 1.0
  m_19: 1.0
  l_19: 1.0
  m_20: 1.0
  l_20: 1.0
  m_21: 1.0
  l_21: 1.0
  m_22: 1.0
  l_22: 1.0
  m_23: 1.0
  l_23: 1.0
  m_24: 1.0
  l_24: 1.0
  m_25: 1.0
  l_25: 1.0
  m_26: 1.0
  l_26: 1.0
  m_27: 1.0
  l_27: 1.0
  m_28: 1.0
  l_28: 1.0
  m_29: 1.0
  l_29: 1.0
  m_30: 1.0
  l_30: 1.0
  m_31: 1.0
  l_31: 1.0
  m_32: 1.0
  l_32: 1.0
  m_33: 1.0
  l_33: 1.0
  m_34: 1.0
  l_34: 1.0
  m_35: 1.0
  l_35: 1.0
  m_36: 1.0
  l_36: 1.0
  m_37: 1.0
  l_37: 1.0
  m_38: 1.0
  l_38: 1.0
  m_39: 1.0
  l_39: 1.0
  m_40: 1.0
  l_40: 1.0
  m_41: 1.0
  l_41: 1.0
  m_42: 1.0
  l_42: 1.0
  m_43: 1.0
  l_43: 1.0
  m_44: 1.0
  l_44: 1.0
  m_45: 1.0
  l_45: 1.0
  m_46: 1.0
  l_46: 1.0
  m_47: 1.0
  l_47: 1.0
  m_48: 1.0
  l_48: 1.0
  m_49: 1.0
  l_49: 1.0
  m_50: 1.0
  l_50: 1.0
  m_51: 1.0
  l_51: 1.0
  m_52: 1.0
  l_52: 1.0
  m_53: 1.0
  l_53: 1.0
  m_54: 1.0
  l_54: 1.0
  m_55: 1.0
  l_55: 1.0
  m_56: 1.0
  l_56: 1.0
  m_57: 1.0
  l_57: 1.0
  m_58: 1.0
  l_58: 1.0
  m_59: 1.0
  l_59: 1.0
  m_60: 1.0
  l_60: 1.0
definitions:
  x_1: l_1*sin(theta_1)
  y_1: -l_1*cos(theta_1)
  x_2: x_1 + l_2*sin(theta_2)
  y_2: y_1 - l_2*cos(theta_2)
  x_3: x_2 + l_3*sin(theta_3)
  y_3: y_2 - l_3*cos(theta_3)
  x_4: x_3 + l_4*sin(theta_4)
  y_4: y_3 - l_4*cos(theta_4)
  x_5: x_4 + l_5*sin(theta_5)
  y_5: y_4 - l_5*cos(theta_5)
  x_6: x_5 + l_6*sin(theta_6)
  y_6: y_5 - l_6*cos(theta_6)
  x_7: x_6 + l_7*sin(theta_7)
  y_7: y_6 - l_7*cos(theta_7)
  x_8: x_7 + l_8*sin(theta_8)
  y_8: y_7 - l_8*cos(theta_8)
  x_9: x_8 + l_9*sin(theta_9)
  y_9: y_8 - l_9*cos(theta_9)
  x_10: x_9 + l_10*sin(theta_10)
  y_10: y_9 - l_10*cos(theta_10)
  x_11: x_10 + l_11*sin(theta_11)
  y_11: y_10 - l_11*cos(theta_11)
  x_12: x_11 + l_12*sin(theta_12)
  y_12: y_11 - l_12*cos(theta_12)
  x_13: x_12 + l_13*sin(theta_13)
  y_13: y_12 - l_13*cos(theta_13)
  x_14: x_13 + l_14*sin(theta_14)
  y_14: y_13 - l_14*cos(theta_14)
  x_15: x_14 + l_15*sin(theta_15)
  y_15: y_14 - l_15*cos(theta_15)
  x_16: x_15 + l_16*sin(theta_16)
  y_16: y_15 - l_16*cos(theta_16)
  x_17: x_16 + l_17*sin(theta_17)
  y_17: y_16 - l_17*cos(theta_17)
  x_18: x_17 + l_18*sin(theta_18)
  y_18: y_17 - l_18*cos(theta_18)
  x_19: x_18 + l_19*sin(theta_19)
  y_19: y_18 - l_19*cos(theta_19)
  x_20: x_19 + l_20*sin(theta_20)
  y_20: y_19 - l_20*cos(theta_20)
  x_21: x_20 + l_21*sin(theta_21)
  y_21: y_20 - l_21*cos(theta_21)
  x_22: x_21 + l_22*sin(theta_22)
  y_22: y_21 - l_22*cos(theta_22)
  x_23: x_22 + l_23*sin(theta_23)
  y_23: y_22 - l_23*cos(theta_23)
  x_24: x_23 + l_24*sin(theta_24)
  y_24: y_23 - l_24*cos(theta_24)
  x_25: x_24 + l_25*sin(theta_25)
  y_25: y_24 - l_25*cos(theta_25)
  x_26: x_25 + l_26*sin(theta_26)
  y_26: y_25 - l_26*cos(theta_26)
  x_27: x_26 + l_27*sin(theta_27)
  y_27: y_26 - l_27*cos(theta_27)
  x_28: x_27 + l_28*sin(theta_28)
  y_28: y_27 - l_28*cos(theta_28)
  x_29: x_28 + l_29*sin(theta_29)
  y_29: y_28 - l_29*cos(theta_29)
  x_30: x_29 + l_30*sin(theta_30)
  y_30: y_29 - l_30*cos(theta_30)
  x_31: x_30 + l_31*sin(theta_31)
  y_31: y_30 - l_31*cos(theta_31)
  x_32: x_31 + l_32*sin(theta_32)
  y_32: y_31 - l_32*cos(theta_32)
  x_33: x_32 + l_33*sin(theta_33)
  y_33: y_32 - l_33*cos(theta_33)
  x_34: x_33 + l_34*sin(theta_34)
  y_34: y_33 - l_34*cos(theta_34)
  x_35: x_34 + l_35*sin(theta_35)
  y_35: y_34 - l_35*cos(theta_35)
  x_36: x_35 + l_36*sin(theta_36)
  y_36: y_35 - l_36*cos(theta_36)
  x_37: x_36 + l_37*sin(theta_37)
  y_37: y_36 - l_37*cos(theta_37)
  x_38: x_37 + l_38*sin(theta_38)
  y_38: y_37 - l_38*cos(theta_38)
  x_39: x_38 + l_39*sin(theta_39)
  y_39: y_38 - l_39*cos(theta_39)
  x_40: x_39 + l_40*sin(theta_40)
  y_40: y_39 - l_40*cos(theta_40)
  x_41: x_40 + l_41*sin(theta_41)
  y_41: y_40 - l_41*cos(theta_41)
  x_42: x_41 + l_42*sin(theta_42)
  y_42: y_41 - l_42*cos(theta_42)
  x_43: x_42 + l_43*sin(theta_43)
  y_43: y_42 - l_43*cos(theta_43)
  x_44: x_43 + l_44*sin(theta_44)
  y_44: y_43 - l_44*cos(theta_44)
  x_45: x_44 + l_45*sin(theta_45)
  y_45: y_44 - l_45*cos(theta_45)
  x_46: x_45 + l_46*sin(theta_46)
  y_46: y_45 - l_46*cos(theta_46)
  x_47: x_46 + l_47*sin(theta_47)
  y_47: y_46 - l_47*cos(theta_47)
  x_48: x_47 + l_48*sin(theta_48)
  y_48: y_47 - l_48*cos(theta_48)
  x_49: x_48 + l_49*sin(theta_49)
  y_49: y_48 - l_49*cos(theta_49)
  x_50: x_49 + l_50*sin(theta_50)
  y_50: y_49 - l_50*cos(theta_50)
  x_51: x_50 + l_51*sin(theta_51)
  y_51: y_50 - l_51*cos(theta_51)
  x_52: x_51 + l_52*sin(theta_52)
  y_52: y_51 - l_52*cos(theta_52)
  x_53: x_52 + l_53*sin(theta_53)
  y_53: y_52 - l_53*cos(theta_53)
  x_54: x_53 + l_54*sin(theta_54)
  y_54: y_53 - l_54*cos(theta_54)
  x_55: x_54 + l_55*sin(theta_55)
  y_55: y_54 - l_55*cos(theta_55)
  x_56: x_55 + l_56*sin(theta_56)
  y_56: y_55 - l_56*cos(theta_56)
  x_57: x_56 + l_57*sin(theta_57)
  y_57: y_56 - l_57*cos(theta_57)
  x_58: x_57 + l_58*sin(theta_58)
  y_58: y_57 - l_58*cos(theta_58)
  x_59: x_58 + l_59*sin(theta_59)
  y_59: y_58 - l_59*cos(theta_59)
  x_60: x_59 + l_60*sin(theta_60)
  y_60: y_59 - l_60*cos(theta_60)
particles:
  bob_1: {mass: m_1, position: [x_1, y_1]}
  bob_2: {mass: m_2, position: [x_2, y_2]}
  bob_3: {mass: m_3, position: [x_3, y_3]}
  bob_4: {mass: m_4, position: [x_4, y_4]}
  bob_5: {mass: m_5, position: [x_5, y_5]}
  bob_6: {mass: m_6, position: [x_6, y_6]}
  bob_7: {mass: m_7, position: [x_7, y_7]}
  bob_8: {mass: m_8, position: [x_8, y_8]}
  bob_9: {mass: m_9, position: [x_9, y_9]}
  bob_10: {mass: m_10, position: [x_10, y_10]}
  bob_11: {mass: m_11, position: [x_11, y_11]}
  bob_12: {mass: m_12, position: [x_12, y_12]}
  bob_13: {mass: m_13, position: [x_13, y_13]}
  bob_14: {mass: m_14, position: [x_14, y_14]}
  bob_15: {mass: m_15, position: [x_15, y_15]}
  bob_16: {mass: m_16, position: [x_16, y_16]}
  bob_17: {mass: m_17, position: [x_17, y_17]}
  bob_18: {mass: m_18, position: [x_18, y_18]}
  bob_19: {mass: m_19, position: [x_19, y_19]}
  bob_20: {mass: m_20, position: [x_20, y_20]}
  bob_21: {mass: m_21, position: [x_21, y_21]}
  bob_22: {mass: m_22, position: [x_22, y_22]}
  bob_23: {mass: m_23, position: [x_23, y_23]}
  bob_24: {mass: m_24, position: [x_24, y_24]}
  bob_25: {mass: m_25, position: [x_25, y_25]}
  bob_26: {mass: m_26, position: [x_26, y_26]}
  bob_27: {mass: m_27, position: [x_27, y_27]}
  bob_28: {mass: m_28, position: [x_28, y_28]}
  bob_29: {mass: m_29, position: [x_29, y_29]}
  bob_30: {mass: m_30, position: [x_30, y_30]}
  bob_31: {mass: m_31, position: [x_31, y_31]}
  bob_32: {mass: m_32, position: [x_32, y_32]}
  bob_33: {mass: m_33, position: [x_33, y_33]}
  bob_34: {mass: m_34, position: [x_34, y_34]}
  bob_35: {mass: m_35, position: [x_35, y_35]}
  bob_36: {mass: m_36, position: [x_36, y_36]}
  bob_37: {mass: m_37, position: [x_37, y_37]}
  bob_38: {mass: m_38, position: [x_38, y_38]}
  bob_39: {mass: m_39, position: [x_39, y_39]}
  bob_40: {mass: m_40, position: [x_40, y_40]}
  bob_41: {mass: m_41, position: [x_41, y_41]}
  bob_42: {mass: m_42, position: [x_42, y_42]}
  bob_43: {mass: m_43, position: [x_43, y_43]}
  bob_44: {mass: m_44, position: [x_44, y_44]}
  bob_45: {mass: m_45, position: [x_45, y_45]}
  bob_46: {mass: m_46, position: [x_46, y_46]}
  bob_47: {mass: m_47, position: [x_47, y_47]}
  bob_48: {mass: m_48, position: [x_48, y_48]}
  bob_49: {mass: m_49, position: [x_49, y_49]}
  bob_50: {mass: m_50, position: [x_50, y_50]}
  bob_51: {mass: m_51, position: [x_51, y_51]}
  bob_52: {mass: m_52, position: [x_52, y_52]}
  bob_53: {mass: m_53, position: [x_53, y_53]}
  bob_54: {mass: m_54, position: [x_54, y_54]}
  bob_55: {mass: m_55, position: [x_55, y_55]}
  bob_56: {mass: m_56, position: [x_56, y_56]}
  bob_57: {mass: m_57, position: [x_57, y_57]}
  bob_58: {mass: m_58, position: [x_58, y_58]}
  bob_59: {mass: m_59, position: [x_59, y_59]}
  bob_60: {mass: m_60, position: [x_60, y_60]}
potential: m_1*g*y_1 + m_2*g*y_2 + m_3*g*y_3 + m_4*g*y_4 + m_5*g*y_5 + m_6*g*y_6 + m_7*g*y_7 + m_8*g*y_8 + m_9*g*y_9 + m_10*g*y_10 + m_11*g*y_11 + m_12*g*y_12 + m_13*g*y_13 + m_14*g*y_14 + m_15*g*y_15 + m_16*g*y_16 + m_17*g*y_17 + m_18*g*y_18 + m_19*g*y_19 + m_20*g*y_20 + m_21*g*y_21 + m_22*g*y_22 + m_23*g*y_23 + m_24*g*y_24 + m_25*g*y_25 + m_26*g*y_26 + m_27*g*y_27 + m_28*g*y_28 + m_29*g*y_29 + m_30*g*y_30 + m_31*g*y_31 + m_32*g*y_32 + m_33*g*y_33 + m_34*g*y_34 + m_35*g*y_35 + m_36*g*y_36 + m_37*g*y_37 + m_38*g*y_38 + m_39*g*y_39 + m_40*g*y_40 + m_41*g*y_41 + m_42*g*y_42 + m_43*g*y_43 + m_44*g*y_44 + m_45*g*y_45 + m_46*g*y_46 + m_47*g*y_47 + m_48*g*y_48 + m_49*g*y_49 + m_50*g*y_50 + m_51*g*y_51 + m_52*g*y_52 + m_53*g*y_53 + m_54*g*y_54 + m_55*g*y_55 + m_56*g*y_56 + m_57*g*y_57 + m_58*g*y_58 + m_59*g*y_59 + m_60*g*y_60
initial: {theta_1: 0.1, theta_2: 0.2, theta_3: 0.3, theta_4: 0.4, theta_5: 0.5, theta_6: 0.6, theta_7: 0.7, theta_8: 0.8, theta_9: 0.9, theta_10: 1.0, theta_11: 1.1, theta_12: 1.2, theta_13: 1.3, theta_14: 1.4, theta_15: 1.5, theta_16: 1.6, theta_17: 1.7, theta_18: 1.8, theta_19: 1.9, theta_20: 2.0, theta_21: 2.1, theta_22: 2.2, theta_23: 2.3, theta_24: 2.4, theta_25: 2.5, theta_26: 2.6, theta_27: 2.7, theta_28: 2.8, theta_29: 2.9, theta_30: 3.0, theta_31: 3.1, theta_32: 3.2, theta_33: 3.3, theta_34: 3.4, theta_35: 3.5, theta_36: 3.6, theta_37: 3.7, theta_38: 3.8, theta_39: 3.9, theta_40: 4.0, theta_41: 4.1, theta_42: 4.2, theta_43: 4.3, theta_44: 4.4, theta_45: 4.5, theta_46: 4.6, theta_47: 4.7, theta_48: 4.8, theta_49: 4.9, theta_50: 5.0, theta_51: 5.1, theta_52: 5.2, theta_53: 5.3, theta_54: 5.4, theta_55: 5.5, theta_56: 5.6, theta_57: 5.7, theta_58: 5.8, theta_59: 5.9, theta_60: 6.0}
