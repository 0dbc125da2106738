# When does the saturation of eq. (29) matter? (issue 18, docs/saturation-study.md)
# One factor at a time around the paper scenario, Monte Carlo draws per cell, and the paired
# ratio eq29 / other of each index, draw by draw (the same drawn plant for every controller).
#   snarc sweep --study scenarios/studies/saturation.yaml -o out/saturation      (the full study)
#   snarc sweep --study scenarios/studies/saturation.yaml --quick -o out/quick   (the CTest version)
# Schema: docs/saturation-study.md "The study file".
name: saturation
scenario: builtin:paper_scara
# Every cell: 20 s runs (about 3 periods of the path; the paper runs 60 s), a drawn plant per
# draw (masses +-10 %, friction +-20 %, initial offset +-0.05 rad), and the saturated controllers
# allowed below their certified bound so that a lower u_max can be run (the clamp then acts).
set:
  - timing.duration=20
  - uncertainty.mass=0.1
  - uncertainty.friction=0.2
  - uncertainty.initial_q=0.05
  - controllers[eq29].allow_uncertified=true
  - controllers[tanh].allow_uncertified=true
controllers: [eq29, tanh, unsaturated, pd]
draws: 10
seed: 1
cells:
  - name: nominal
  - {name: omega=0.5, set: [trajectory.omega=0.5]}        # trajectory speed, rad/s (nominal 1)
  - {name: omega=1.5, set: [trajectory.omega=1.5]}
  - {name: omega=2, set: [trajectory.omega=2]}
  - {name: omega=2.5, set: [trajectory.omega=2.5]}
  - {name: u_max=16, set: [plant.joint_defaults.motor.u_max=16]}   # supply voltage, V (nominal 24)
  - {name: u_max=12, set: [plant.joint_defaults.motor.u_max=12]}
  - {name: m2=8, set: [plant.arm.m2=8]}                    # payload link mass, kg (nominal 4)
  - {name: m2=12, set: [plant.arm.m2=12]}
  - {name: Fc=1, set: [plant.joint_defaults.friction.Fc=1, plant.joint_defaults.friction.Fs=1.25]}  # Coulomb, N m (nominal 0.5 / 0.7)
  - {name: Fc=2, set: [plant.joint_defaults.friction.Fc=2, plant.joint_defaults.friction.Fs=2.5]}
  - {name: q0=0.35, set: ["initial.q=[0.35,-0.35]"]}      # initial offset, rad (nominal 0.2)
  - {name: q0=0.5, set: ["initial.q=[0.5,-0.5]"]}
  - {name: noise=1e-4, set: [plant.joint_defaults.encoder.noise_std=1e-4]}   # encoder noise, rad rms (nominal 0)
  - {name: noise=1e-3, set: [plant.joint_defaults.encoder.noise_std=1e-3]}
  - {name: Ts=0.002, set: [timing.sample_period=0.002]}   # sample period, s (nominal 0.001)
  - {name: Ts=0.004, set: [timing.sample_period=0.004]}
compare:
  reference: eq29
  others: [tanh, unsaturated, pd]
  tolerance: 0.01
# --quick (tests/apps, a few seconds): the nominal cell and the one where the claim flips.
quick:
  cells: [nominal, omega=2]
  draws: 2
  set: [timing.duration=3, timing.final_window=1]
