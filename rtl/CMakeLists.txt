# The RTL: Verilated libraries and lint/synthesis checks.
