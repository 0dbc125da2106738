# defect: MuJoCo plant without a model
plant:
  kind: mujoco
  joints: [{mujoco_joint: joint1}, {mujoco_joint: joint2}]
controllers:
  - name: eq29
