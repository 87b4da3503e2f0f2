"""QObjects that own the worker threads: scanning, locating, sending a plan to the arm."""
