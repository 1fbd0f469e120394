import sys

from preint_render.cli import main

sys.exit(main())
