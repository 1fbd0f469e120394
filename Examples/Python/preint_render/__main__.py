"""``python3 -m preint_render``: runs the command line (preint_render.cli.main) and exits
with its status. Owns nothing else: no options, no VTK, no rendering."""
import sys

from preint_render.cli import main

sys.exit(main())
