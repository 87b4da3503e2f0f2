"""The station check: each device on its own (LiDAR, drive, arm) and a test scan, every step
PASS or FAIL with what to do next (``truckloc station check`` and the technician's page)."""
