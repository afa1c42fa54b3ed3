import sys

from jns.cli import main

sys.exit(main())
