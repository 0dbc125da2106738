# defect: tab-indented YAML
timing:
	duration: 3
controllers:
  - name: eq29
