# defect: break-away level below the Coulomb level
plant:
  joint_defaults:
    friction: {model: stiction, Fc: 0.5, Fs: 0.3}
controllers:
  - name: eq29
