"""``python -m sixpoint``: the library's command line (:mod:`sixpoint.cli`) with the study's
``reproduce`` (:mod:`sixpoint.study.commands`).  This program is the one place where the two
layers meet; the library itself never imports the study."""

import sys

from .cli import main


def _study_commands():
    try:
        from .study.commands import add_reproduce
    except ImportError:         # the study's extra is not installed: ``solve`` only
        return ()
    return (add_reproduce,)


if __name__ == "__main__":
    sys.exit(main(extensions=_study_commands()))
