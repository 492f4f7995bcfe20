import sys

from sapcosim.cosim.cli import main

sys.exit(main())
