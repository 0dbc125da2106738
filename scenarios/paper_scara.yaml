# The experiment of section 4 of the paper (Pourrahim et al.), reproduced in simulation:
# joints 1-2 of an IBM 7547-like SCARA tracking the infinity-shaped path, the saturated
# controller with the saturation of eq. (29), with tanh, without saturation, and two
# baselines. Schema: docs/scenarios.md. Numbers the paper does not give are marked
# "# assumption: <reason>"; the plant numbers are those of docs/plant-model.md.
name: paper_scara
seed: 1                     # assumption: any fixed seed (sensor noise and disturbances are off)

timing:
  sample_period: 0.001      # assumption: the paper gives no rate; 1 kHz is typical for an Arduino Due loop
  integrator: dopri5        # error-controlled Dormand-Prince 5(4) (docs/plant-model.md "Integration")
  tolerance: 1.0e-10        # its local error tolerance: every index within 1e-6 of a 1e-5 s RK4 run (docs/performance.md)
  plant_step: 0.001         # its largest step: one sample
  duration: 60              # assumption: the paper gives no run length; ~10 periods of the path
  final_window: 6.283       # assumption: T_L is not given; one period of the path (2 pi / omega)
  divergence_velocity: 100  # assumption: stop a run whose joint speed exceeds 100 rad/s

plant:
  kind: scara2
  arm: {l1: 0.5, l2: 0.45, m1: 6, m2: 4, lc1: 0.25, lc2: 0.2, I1: 0.125, I2: 0.0675, g: 9.81}  # assumption: IBM 7547-like SCARA (docs/plant-model.md)
  motors_enabled: true      # the paper's command is a motor voltage
  pwm_bits: 13              # paper: 13-bit PWM
  joint_defaults:           # shared by both joints, overridden per joint below
    friction: {model: smooth, Fc: 0.5, Fs: 0.7, v_eps: 0.01}    # assumption: a few % of the peak torque
    motor: {Kt: 0.1, Kb: 0.1, R: 2, Lm: 0, n: 100, eta: 0.85, Jm: 1.2e-5, bm: 1.0e-5, u_max: 24}  # assumption: 24 V-class geared servo motor
    encoder: {counts_per_rev: 200000, noise_std: 0}             # assumption: 500 lines x4 x 100:1 gear
    disturbance: {sin_amp: 0, step_value: 0, rand_std: 0}       # assumption: no external disturbance
  joints:
    - {damping: 1.0}        # assumption: gearbox/bearing viscous loss, N m s/rad
    - {damping: 0.5}        # assumption: gearbox/bearing viscous loss, N m s/rad

trajectory:
  kind: infinity
  cx: 0.63                  # paper: x = 63 + 25 sin t (read as cm)
  cy: 0.0
  a: 0.25                   # paper: 25 (cm); the text's "radius 20 cm" is the alternative
  omega: 1.0                # paper: sin t, sin 2t
  t_ramp: 0                 # assumption: the path starts at full speed, as printed
  elbow: down               # assumption: either elbow reaches the path

initial:
  q: [0.2, -0.2]            # assumption: the paper gives no initial error; starting 0.2 rad off q_d(0) at rest saturates the feedback
  relative: true
  qd: [0, 0]

uncertainty:                # used by Monte Carlo runs only; fractions of the nominal values
  mass: 0                   # assumption: nominal plant; Monte Carlo studies set spreads with --set
  friction: 0
  damping: 0
  motor: 0
  initial_q: 0              # rad, absolute
  disturbance: 0
  reseed_disturbance: true

controllers:
  # The paper's controller with the saturation of eq. (29).
  - name: eq29
    type: snarc
    # Tuned for this plant (docs/tuning.md): the paper's gains belong to its robot and units.
    error_sat: {kind: linear_tanh, M: 0.1, L: 0.05}     # assumption: M_j, L_j not given (rad); linear up to 50 mrad
    control_sat: {kind: linear_tanh, M: 6, L: 4.8}      # assumption: feedback authority 6 V, the rest of 24 V for the network
    K1: [5, 5]              # tuned: V per rad/s of (qd_o - qd_r); the paper's 0.32, 0.15 are for its robot
    Lambda: [20, 20]        # tuned: 1/s (paper 46, 42); (26) lambda_min > 0.5 holds
    kd: 30                  # tuned: observer gain, 1/s (paper 18)
    Gamma_W: [200, 200]     # tuned: learning rate (paper 2, in its units)
    gamma_alpha: 0.1        # paper
    gamma_d: 150            # paper
    nu: 0.2785              # paper (Lemma 2)
    network:
      count: 32             # assumption: l is not given; docs/tuning.md shows 8..128
      placement: arc_length # assumption: centres along x_d(t) at equal arc length over one period
      width: 0.5            # tuned: width in scaled input coordinates (docs/tuning.md: a trade-off, 0.4 is better on joint 1, worse on joint 2)
      scaling: auto         # assumption: each input scaled by the half-range of x_d
    projection:
      kind: box             # |W_ik| <= w_bar_i: the bound uses sup ||sigma||_1, tighter than the row ball here
      w_bar: [8.4, 8.4]     # tuned: 6 + 8.4 x sup||sigma||_1 (1.94) + 1.5 = 23.8 V <= 24 V (certificate)
      alpha_bar: 1.5        # assumption: not given (V)
      alpha0: 0
      sigma_sup: trajectory # sup of ||sigma(x_d(t))|| along the desired path
    allow_uncertified: false
  # Same controller with tanh saturations (the paper's "tanh" column).
  - name: tanh
    base: eq29
    error_sat: {kind: tanh}
    control_sat: {kind: tanh}
  # Same controller without saturation: not bounded, so not certified (comparison only).
  - name: unsaturated
    base: eq29
    error_sat: {kind: identity}
    control_sat: {kind: identity}
    allow_uncertified: true
  # Baseline: PD on the measured position with a dirty derivative.
  - name: pd
    type: pd
    Kp: [400, 400]          # tuned: V/rad (docs/tuning.md)
    Kd: [10, 10]            # tuned: V s/rad
    derivative_cutoff: 100  # assumption: rad/s
  # Ideal reference: computed torque with the exact model and true velocity.
  - name: computed_torque
    type: computed_torque
    Kp: [400, 400]          # assumption: 1/s^2 (natural frequency 20 rad/s)
    Kd: [40, 40]            # assumption: 1/s (critically damped)
  # Same controller with the network switched off (Gamma_W = 0): shows what the learning does.
  # Fair ablation: the budget the network would use goes to the feedback, so the actuator
  # budget is the same (22.4 + 0.01 x 1.94 + 1.5 = 23.92 V <= 24 V, certified).
  - name: eq29_no_network
    base: eq29
    Gamma_W: [0, 0]
    control_sat: {kind: linear_tanh, M: 22.4, L: 18}  # the whole budget as feedback
    projection: {w_bar: [0.01, 0.01]}                  # W stays 0 (Gamma_W = 0); 0.01 keeps w_bar > 0
  # The same with only eq29's 6 V feedback share ("feedback share only"): mixes the missing
  # learning with the smaller budget; kept to show that the budget alone matters too.
  - name: eq29_no_network_share
    base: eq29
    Gamma_W: [0, 0]
