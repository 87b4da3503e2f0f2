"""The sampling arm's Modbus RTU link (contract register map)."""
