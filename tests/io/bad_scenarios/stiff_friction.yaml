# defect: a smooth friction so narrow (v_eps 1e-6 rad/s: slope 5e5 N m s/rad) that its mode is too fast for the RK4 plant step
plant:
  joint_defaults:
    friction: {v_eps: 1.0e-6}
controllers:
  - name: eq29
