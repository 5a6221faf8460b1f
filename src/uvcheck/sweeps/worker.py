"""Set-up of each worker process of the local cluster `uvcheck sweep` starts (a Dask
preload, run as each worker starts, again after a restart).

The workers share the terminal's process group, so a Ctrl-C reaches them too; the sweep's
own process stops them, so they ignore it (instead of one traceback each). Their log lines
(a cancelled task, memory warnings) are the cluster's business: the sweep reports each
cell's outcome in its row and its progress line.
"""
from __future__ import annotations

import logging
import signal
import threading


def dask_setup(worker) -> None:
    """Dask calls this in each worker as it starts (`preload=["uvcheck.sweeps.worker"]`)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    logging.getLogger("distributed").setLevel(logging.CRITICAL)
