# defect: no controller
controllers: []
