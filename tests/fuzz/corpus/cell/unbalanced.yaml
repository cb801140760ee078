rtgen_cell: 1
tasks: [
