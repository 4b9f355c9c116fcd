# The paper's numbers that tensim is compared with, in one place (read by the tests and by
# `tensim report`). Paper: Wang & Liu (2018), "Dynamic response of platform-riser coupling
# system with hydro-pneumatic tensioner", Ocean Engineering, doi 10.1016/j.oceaneng.2018.08.004.
# SI units (N, m, J); loss ratios in percent. Coupled values are read from the paper's
# 800-1000 s plots and quoted in its text; tolerances are tensim's validation targets
# (docs/fatigue.md#report).
paper: "Wang & Liu (2018), Ocean Engineering, doi 10.1016/j.oceaneng.2018.08.004"

single_cylinder:
  source: "Sec. 3.2, Figs 5-7 (one Table 1 cylinder, prescribed stroke s = 5 sin(2 pi t / 10) m)"
  nonlinear_tension: [1.9e+6, 2.68e+6]        # [N] Fig. 5, Curve 1 ("1.9 MN to 2.68 MN")
  loss_ratio_percent:                       # Fig. 7, maximum over the cycle
    total: 13.6
    viscous: 10.4
    stribeck: 2.1
    pressure: 2.2
  # tensim's exact values of the resolved model (two independent solvers, one event-driven),
  # the reference the single-cylinder tests and the report compare with
  exact:
    nonlinear_tension: [1.908945e+6, 2.682622e+6]
    hysteretic_tension: [1.795447e+6, 2.788087e+6]
    loss_ratio_percent: {total: 13.666, viscous: 10.495, stribeck: 2.241, pressure: 2.281}
    energy_per_cycle: 4.4765e+6              # [J] = pi kv w a^2 + 4 a (Fs + Fc) + ~100 J
  tolerance: {tension_relative: 5.0e-4, ratio_exact_pp: 0.05, ratio_paper_pp: 0.2, energy_relative: 1.0e-3}

coupled:
  regular1:
    title: "regular waves 1 (Stokes 2, a = 5 m, T = 10 s)"
    source: "Sec. 4.2, Figs 9-11 (text: 5.728-6.605 MN and 5.948-6.397 MN)"
    tension: {hysteretic: [5.728e+6, 6.605e+6], nonlinear: [5.948e+6, 6.397e+6]}
    relative_displacement: [5.4, 7.8]       # [m] Fig. 11a axis, reported only
    tolerance: {extremes: 0.02, range: 0.10}
  regular2:
    title: "regular waves 2 (Stokes 2, a = 5 m, T = 15 s)"
    source: "Sec. 4.2, Fig. 12 (text: 2-10.5 m, 5.19-7.15 MN)"
    tension: {hysteretic: [5.19e+6, 7.15e+6]}
    relative_displacement: [2.0, 10.5]
    tolerance: {range: 0.10}
  irregular:
    title: "irregular waves (PM, Hs = 5 m, Tz = 10 s)"
    source: "Sec. 4.3, Figs 14-16 (text: 5.635-6.579 MN, 5.826-6.356 MN, 4.85-7.3 m)"
    tension: {hysteretic: [5.635e+6, 6.579e+6], nonlinear: [5.826e+6, 6.356e+6]}
    relative_displacement: [4.85, 7.3]
    tolerance: {extremes: 0.03, range: 0.20}
  seeds: [1, 2, 3, 4, 5]
  hysteretic_to_nonlinear_range: [1.6, 2.4]  # finding: about 2x (tensim target band)

fatigue_closed_form:
  source: "axial only, SCF 1, curve D seawater CP, one cycle per 10 s wave, paper's regular waves 1 ranges"
  tension_range: {hysteretic: 0.877e+6, nonlinear: 0.449e+6}   # [N] = 6.605 - 5.728, 6.397 - 5.948
  damage_ratio: 28.4                                          # (0.877 / 0.449)^5
