# defect: MuJoCo model file that does not exist
plant:
  kind: mujoco
  model: no_such_model.xml
  joints: [{mujoco_joint: joint1}, {mujoco_joint: joint2}]
controllers:
  - name: eq29
