"""The station program: the Qt window and the ``truckloc`` command line."""

import os

# The method's matrix products are tiny (N x 2 by 2, N x 3 by 3): BLAS threads cost more than
# they give there, and on a busy station PC a descheduled BLAS thread stalls every product
# (bench/speed.py: locate 30 % slower with two BLAS threads on a loaded 2-core machine).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
