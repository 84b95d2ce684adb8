"""``python -m codegen``: regenerate generated/ and build the FMUs."""
import sys

from .cli import main

sys.exit(main())
