# defect: mujoco_joint on an analytic plant
plant:
  joints: [{mujoco_joint: j1}, {}]
controllers:
  - name: eq29
