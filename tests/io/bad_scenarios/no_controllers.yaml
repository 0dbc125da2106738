# defect: controllers missing
name: x
