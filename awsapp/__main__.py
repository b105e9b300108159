"""`python -m awsapp`: the GUI without arguments, otherwise a command (see awsapp.cli)."""

import multiprocessing
import sys

from awsapp.cli import main

if __name__ == "__main__":
    # In the frozen bundle a worker process of `awsapp batch` (spawn) starts this same
    # program: freeze_support runs the worker's task instead of the command line.
    multiprocessing.freeze_support()
    sys.exit(main())
