# A 6-DOF PUMA 560-class arm (models/arm6.xml, inertial data of Armstrong, Khatib, Burdick 1986)
# on the MuJoCo plant, under gravity, tracking a periodic joint-space sinusoid through the
# workspace: the paper's controller with the saturation of eq. (29), with tanh, without
# saturation, without learning, and two baselines. Schema: docs/scenarios.md; how the gains
# were chosen: docs/arm6.md. Numbers without a published source are marked
# "# assumption: <reason>"; "tuned" values come from the sweeps in docs/arm6.md.
name: arm6_puma
seed: 1                     # assumption: any fixed seed (sensor noise and disturbances are off)

timing:
  sample_period: 0.001      # assumption: 1 kHz joint-servo rate
  plant_step: 0.001         # RK4 at 1 ms: the e_f of eq29 agrees with a 0.1 ms step within 3 % (docs/arm6.md); 10x faster
  duration: 50.266          # 4 periods of x_d (4 x 4 pi s): the network learns over the first 2-3
  final_window: 12.566      # T_L = one period of x_d (4 pi s)
  divergence_velocity: 20   # assumption: stop a run whose joint speed exceeds 20 rad/s (PUMA joints: < 10 rad/s)

plant:
  kind: mujoco
  model: ../models/arm6.xml
  # Torque interface: the controller output is the joint torque (N m), limited per joint below.
  # The motors' rotor inertia G^2 Jm stays in the model as armature (arm6.xml), and their
  # viscous friction G^2 B is the joint damping below, so the drive train is still there;
  # the DC-motor voltage model was not needed to show the certificate against the published
  # torque limits.
  motors_enabled: false
  pwm_bits: 0               # no PWM quantization with a torque command
  joint_defaults:
    # assumption: no Coulomb friction. The published levels (Corke mdl_puma560 Tc, about
    # 26, 10.6, 6.4, 1.1, 0.85, 0.55 N m at the links) can be switched on with --set;
    # docs/arm6.md gives the result (eq29 still 2-20x below the no-learning variant).
    friction: {model: none}
    disturbance: {sin_amp: 0, step_value: 0, rand_std: 0}   # assumption: no external disturbance
  # torque_limit: PUMA 560 maximum joint torques, N m, B. Armstrong, O. Khatib, J. Burdick,
  #   "The explicit dynamic model and inertial parameters of the PUMA 560 arm", IEEE ICRA 1986,
  #   Table 7 "Maximum Torque" (as quoted in secondary sources; the table itself was not seen).
  # damping: reflected motor viscous friction G^2 B, the values of models/arm6.xml (same source
  #   via Corke's mdl_puma560), N m s/rad.
  # encoder: assumption: 250-line encoders x4 on the motor shaft (1000 counts per motor turn)
  #   times the gear ratio G of arm6.xml, rounded: 62611, 107815, 53706, 76036, 71923, 76686.
  joints:
    - {mujoco_joint: joint1, damping: 5.801822, torque_limit: 97.6, encoder: {counts_per_rev: 62611}}
    - {mujoco_joint: joint2, damping: 9.496869, torque_limit: 186.4, encoder: {counts_per_rev: 107815}}
    - {mujoco_joint: joint3, damping: 3.980426, torque_limit: 89.4, encoder: {counts_per_rev: 53706}}
    - {mujoco_joint: joint4, damping: 0.411645, torque_limit: 24.2, encoder: {counts_per_rev: 76036}}
    - {mujoco_joint: joint5, damping: 0.427283, torque_limit: 20.1, encoder: {counts_per_rev: 71923}}
    - {mujoco_joint: joint6, damping: 0.215823, torque_limit: 21.3, encoder: {counts_per_rev: 76686}}

trajectory:
  # q_d,i = offset_i + amp_i sin(omega_i t + phase_i). assumption: a motion through the
  # workspace inside the joint limits of arm6.xml with > 0.5 rad margin (q2 in [-0.2, 1.0],
  # q3 in [-1.2, 0], shoulder and elbow loaded by the torque q_d needs peaks at ~50 N m on joint 2).
  # omega in {0.5, 1} rad/s: 0.5 divides 1, so x_d has the period 4 pi s and the network can
  # learn one periodic feedforward. phase pi/2: q_d starts at rest (qd_d(0) = 0).
  kind: joint_sinusoid
  offset: [0, 0.4, -0.6, 0, 0, 0]
  amp: [0.8, 0.6, 0.6, 0.8, 0.5, 0.8]
  omega: [0.5, 1.0, 0.5, 1.0, 1.0, 0.5]
  phase: [1.5708, 1.5708, 1.5708, 1.5708, 1.5708, 1.5708]

initial:
  q: [0.1, -0.1, 0.1, -0.1, 0.1, -0.1]   # assumption: 0.1 rad off q_d(0), at rest: the feedback saturates at the start
  relative: true
  qd: [0, 0, 0, 0, 0, 0]

uncertainty:                # used by Monte Carlo runs only; fractions of the nominal values
  mass: 0
  friction: 0
  damping: 0
  motor: 0
  initial_q: 0
  disturbance: 0
  reseed_disturbance: true

controllers:
  # The paper's controller with the saturation of eq. (29), tuned for this arm (docs/arm6.md).
  - name: eq29
    type: snarc
    error_sat: {kind: linear_tanh, M: 0.1, L: 0.05}   # assumption: rad; linear up to 50 mrad, as in paper_scara
    # Feedback authority M_i, N m: about 1/3 to 1/2 of each joint's limit; the rest of the
    # certificate budget goes to the network (gravity feedforward on joints 2-3).
    control_sat: {kind: linear_tanh, M: [40, 60, 40, 10, 10, 10], L: [32, 48, 32, 8, 8, 8]}
    # tuned: N m s/rad, scaled with each joint's inertia (armature G^2 Jm of arm6.xml 0.78,
    # 2.32, 0.58, 0.19, 0.17, 0.19 kg m^2, plus the links on joints 1-3); K1 Lambda is the
    # position stiffness of the linear region (1200 ... 60 N m/rad).
    K1: [60, 100, 40, 4, 4, 3]
    Lambda: [20, 20, 20, 20, 20, 20]   # tuned: 1/s; (26) lambda_min > 0.5 holds
    kd: 30                  # tuned: observer pole, 1/s; 15 goes unstable, 45-60 only add quantization noise
    # tuned: learning rate per joint ~ 1.5 K1 (the learning loop acts like an integral gain
    # Gamma_W ||sigma||^2 on the joint's inertia); 2x these values destabilizes joint 3,
    # 0.5x learns more slowly (docs/arm6.md).
    Gamma_W: [100, 150, 75, 5, 5, 4]
    gamma_alpha: 0.1        # paper
    gamma_d: 150            # paper
    nu: 0.2785              # paper (Lemma 2)
    network:
      count: 64             # tuned: 32 centres leave joint 2 at 5 mrad (too coarse along the 18-D x_d)
      placement: arc_length # centres along one period of x_d at equal arc length
      width: 0.7            # tuned: in scaled input units (0.5 and 1.0 are close; 0.7 best overall)
      scaling: auto         # each of the 18 inputs scaled by the half-range of x_d
    projection:
      kind: box             # |W_ik| <= w_bar_i; bound M_i + w_bar_i sup||sigma||_1 (2.78 here) + alpha_bar
      # Certificate per joint (N m): 40 + 10 x 2.78 + 2 = 69.8 <= 97.6; 60 + 30 x 2.78 + 2 = 145.2 <= 186.4;
      # 69.8 <= 89.4; wrist 10 + 2 x 2.78 + 2 = 17.55 <= 20.1 (the tightest limit of joints 4-6).
      w_bar: [10, 30, 10, 2, 2, 2]
      alpha_bar: 2          # assumption: N m
      alpha0: 0
      sigma_sup: trajectory
    allow_uncertified: false
  # Same controller with the network switched off (Gamma_W = 0): shows what the learning does.
  - name: eq29_no_network
    base: eq29
    Gamma_W: [0, 0, 0, 0, 0, 0]
  # Same controller with tanh saturations.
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
  # Baseline: PD on the measured position, the stiffness K1 Lambda and damping K1 of eq29's
  # linear region, no gravity compensation.
  - name: pd
    type: pd
    Kp: [1200, 2000, 800, 80, 80, 60]   # N m/rad
    Kd: [60, 100, 40, 4, 4, 3]          # N m s/rad
    derivative_cutoff: 100              # assumption: rad/s
  # Ideal reference: computed torque with the exact model and true velocity.
  - name: computed_torque
    type: computed_torque
    Kp: [400, 400, 400, 400, 400, 400]  # assumption: 1/s^2 (natural frequency 20 rad/s)
    Kd: [40, 40, 40, 40, 40, 40]        # assumption: 1/s (critically damped)
