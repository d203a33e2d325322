# Section VII of Waibel & Kazerooni (1991): the Minnesota robot with motor 2 locked (planar,
# 2 joints), touching a reinforced aluminium wall (rigid). The bounds are the paper's printed
# grid values (a grid can only under-estimate a supremum, so they are taken as given, not
# certified). H of (45) acts on the wall normal x2 (here y).
#
# The three experiments' gains: 1.9e-5 (stable), 5.0e-4 (unstable), 1.0e-4 (stable) m/N;
# this file checks experiment 3.
controller:
  Kp: [100, 100]          # K = [Kp Kv] = [100 10], per joint
  Kv: [10, 10]
  sample_time: 0.00797    # s; the analysis is in continuous time, as the paper's
compliance:
  H0: 1.0e-4              # m/N, experiment 3 (stable in the paper)
  omega: 20               # rad/s
  directions: [y]         # x2, the wall normal
environment:
  model: spring
  stiffness: rigid
analysis:
  lti: exact              # or paper (alpha_S = 1/Kp, alpha_T = 1, alpha_K = Kp)
bounds:
  alpha_M: 2.86           # kg m^2, sup sigma_max(M-bar) over the paper's grid
  alpha_JI: 13.82         # rad/m, sup sigma_max(J^-1) over the paper's grid
