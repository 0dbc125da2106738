# defect: joint-sinusoid key on an infinity trajectory
trajectory: {kind: infinity, amp: [0.1, 0.1]}
controllers:
  - name: eq29
