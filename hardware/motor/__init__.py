"""The rotation drive of the scanner: a servo/stepper drive on Modbus RTU."""
