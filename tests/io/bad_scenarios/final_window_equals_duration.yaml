# defect: T_L not below the duration
timing: {duration: 5, final_window: 5}
controllers:
  - name: eq29
