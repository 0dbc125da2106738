# defect: PWM resolution above 16 bits
plant: {pwm_bits: 17}
controllers:
  - name: eq29
