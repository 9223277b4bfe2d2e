"""Where the bundled sensors and segmenter configs are found, as the CLI finds them."""
import os

_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
# Repository-relative folders and where the package keeps them.
_PACKAGED = {"sensors/": "sensors/", "segmenter/configs/": "configs/"}


def bundled_file(relative):
    """A bundled file named relative to the repository, e.g. "sensors/os1-128.yaml": taken from
    the current folder when it is there, else from the package's copy."""
    if os.path.exists(relative):
        return relative
    for prefix, folder in _PACKAGED.items():
        if relative.startswith(prefix):
            packaged = os.path.join(_DATA, folder, relative[len(prefix):])
            if os.path.exists(packaged):
                return packaged
    return relative
