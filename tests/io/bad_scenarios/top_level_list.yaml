# defect: document that is a list
- name: eq29
