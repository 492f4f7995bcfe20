import sys

from sapcosim.cosim.entry import main

sys.exit(main())
